#include "glb_writer.hpp"

#include <bit>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace previs::io {

namespace {

static_assert(std::endian::native == std::endian::little, "glTF's binary chunk is little-endian, written as in memory");

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;

void append_u32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }

template <typename T>
void append_raw(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

std::string glb_bytes(const Mesh& mesh, const glm::vec3& albedo, float roughness) {
    const std::size_t n = mesh.vertices.size(), m = mesh.indices.size();
    std::string bin;
    bin.reserve(24 * n + 4 * m);
    glm::vec3 lo(0.0f), hi(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& p = mesh.vertices[i].position;
        lo = i == 0 ? p : glm::min(lo, p);
        hi = i == 0 ? p : glm::max(hi, p);
        append_raw(bin, p);
    }
    for (const Vertex& v : mesh.vertices) append_raw(bin, v.normal);
    for (const std::uint32_t index : mesh.indices) append_u32(bin, index);

    using nlohmann::json;
    const json gltf = {
        {"asset", {{"version", "2.0"}, {"generator", "previs"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"mesh", 0}}})},
        {"meshes",
         json::array(
             {{{"primitives",
                json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}, {"material", 0}}})}}})},
        {"materials", json::array({{{"pbrMetallicRoughness",
                                     {{"baseColorFactor", {albedo.x, albedo.y, albedo.z, 1.0f}},
                                      {"metallicFactor", 0.0f},
                                      {"roughnessFactor", roughness}}}}})},
        {"buffers", json::array({{{"byteLength", bin.size()}}})},
        {"bufferViews",
         json::array(
             {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 12 * n}, {"target", kArrayBuffer}},
              {{"buffer", 0}, {"byteOffset", 12 * n}, {"byteLength", 12 * n}, {"target", kArrayBuffer}},
              {{"buffer", 0}, {"byteOffset", 24 * n}, {"byteLength", 4 * m}, {"target", kElementArrayBuffer}}})},
        {"accessors",
         json::array({{{"bufferView", 0},
                       {"componentType", kFloat},
                       {"count", n},
                       {"type", "VEC3"},
                       {"min", {lo.x, lo.y, lo.z}},
                       {"max", {hi.x, hi.y, hi.z}}},
                      {{"bufferView", 1}, {"componentType", kFloat}, {"count", n}, {"type", "VEC3"}},
                      {{"bufferView", 2}, {"componentType", kUnsignedInt}, {"count", m}, {"type", "SCALAR"}}})},
    };
    std::string text = gltf.dump();
    // Each chunk is padded to 4 bytes: the JSON with spaces, the binary with zeros.
    text.append((4 - text.size() % 4) % 4, ' ');
    bin.append((4 - bin.size() % 4) % 4, '\0');

    std::string out;
    append_u32(out, kMagic);
    append_u32(out, 2);
    append_u32(out, std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    append_u32(out, std::uint32_t(text.size()));
    append_u32(out, kJsonChunk);
    out += text;
    append_u32(out, std::uint32_t(bin.size()));
    append_u32(out, kBinChunk);
    out += bin;
    return out;
}

}  // namespace previs::io
