// The MVR export (mvr_file.hpp): GeneralSceneDescription.xml, the types' GDTFs and the venue's
// meshes as .glb, built in memory and saved atomically.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "glb_writer.hpp"
#include "input.hpp"
#include "mvr_scene.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/projector.hpp"
#include "previs/core/raycast.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/transform.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/mvr_file.hpp"
#include "zip_archive.hpp"

namespace previs::io {

namespace {

bool ends_with(const std::string& s, std::string_view tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A stable UUID for `key` (the same show exports the same file): two FNV-1a hashes of it, each
// mixed by splitmix64's finaliser (so that keys alike give UUIDs unalike), with RFC 4122's
// version and variant bits set.
std::string uuid_of(const std::string& key) {
    std::uint64_t halves[2] = {0xcbf29ce484222325ull, 0x84222325cbf29ce4ull};
    for (std::uint64_t& h : halves) {
        for (const char c : key) h = (h ^ std::uint8_t(c)) * 0x100000001b3ull;
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
        h ^= h >> 31;
    }
    halves[0] = (halves[0] & ~0xF000ull) | 0x4000ull;
    halves[1] = (halves[1] & ~(0xC000ull << 48)) | (0x8000ull << 48);
    char hex[33];
    for (int i = 0; i < 16; ++i) {
        const int byte = int((halves[i / 8] >> (8 * (7 - i % 8))) & 0xFF);
        hex[2 * i] = "0123456789ABCDEF"[byte >> 4];
        hex[2 * i + 1] = "0123456789ABCDEF"[byte & 15];
    }
    const std::string h(hex, 32);
    return h.substr(0, 8) + "-" + h.substr(8, 4) + "-" + h.substr(12, 4) + "-" + h.substr(16, 4) + "-" + h.substr(20);
}

// Rotations in their shortest exact form, what rounding left of a whole number (cos 90 degrees'
// 6e-17, 0.99999994) written as that number; offsets in millimetres to 0.1 micrometre, far
// below what a float in metres holds.
std::string rotation_text(float v) {
    const float whole = std::round(v);
    char buffer[32];
    return std::string(
        buffer, std::to_chars(buffer, buffer + sizeof buffer, std::abs(v - whole) < 1e-6f ? whole + 0.0f : v).ptr);
}
std::string millimetre_text(double v) {
    char buffer[64];
    std::string s(buffer, std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 4).ptr);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

// The MVR's "{u}{v}{w}{o}" of a model matrix in metres.
std::string matrix_text(const glm::mat4& m) {
    std::string out;
    for (int column = 0; column < 3; ++column)
        out += "{" + rotation_text(m[column][0]) + "," + rotation_text(m[column][1]) + "," +
               rotation_text(m[column][2]) + "}";
    return out + "{" + millimetre_text(double(m[3][0]) * 1000.0) + "," + millimetre_text(double(m[3][1]) * 1000.0) +
           "," + millimetre_text(double(m[3][2]) * 1000.0) + "}";
}

// A file name the archive can hold: the spec forbids FAT32's and NTFS's reserved characters.
std::string archive_name(const std::string& name) {
    std::string out;
    for (const char c : name)
        out += std::string_view("<>:\"/\\|?*").find(c) != std::string_view::npos || std::uint8_t(c) < 32 ? '_' : c;
    return out.empty() ? "fixture" : out;
}

// `name`, or with " 2", " 3"... before its extension where the archive has one like it: names
// must not differ only in case.
std::string unique_name(const std::string& name, std::set<std::string>& taken) {
    const std::filesystem::path path(name);
    const std::string stem = path.stem().string(), extension = path.extension().string();
    std::string candidate = name;
    for (int n = 2; taken.count(ascii_lower(candidate)); ++n) candidate = stem + " " + std::to_string(n) + extension;
    taken.insert(ascii_lower(candidate));
    return candidate;
}

struct GdtfEntry {
    std::string name;
    std::string bytes;
};

// Type t's GDTF: the file it was read from (a .gdtf, or one inside an MVR), else made from it.
Result<GdtfEntry> gdtf_of(const Show& show, std::size_t t, const std::filesystem::path& show_dir,
                          const std::string& label) {
    const FixtureType& type = show.rig.types[t];
    const std::string file = t < show.type_refs.size() ? show.type_refs[t].file : "";
    if (ends_with(ascii_lower(file), ".gdtf")) {
        const std::filesystem::path path = fixture_type_path(file, show_dir);
        const std::filesystem::path disk = file_on_disk(path);
        const std::string name = path.filename().string();
        if (disk == path) {
            PREVIS_TRY(bytes, read_input_file(path, "GDTF file", kMaxGdtfEntryBytes, "no such GDTF file"));
            return GdtfEntry{name, std::move(bytes)};
        }
        PREVIS_TRY(archive, ZipArchive::open(disk, "MVR file"));
        PREVIS_TRY(bytes, archive.read(path.lexically_relative(disk).generic_string(), kMaxGdtfEntryBytes));
        return GdtfEntry{name, std::move(bytes)};
    }
    const std::string name = archive_name(type.manufacturer + "@" + short_name(type)) + ".gdtf";
    PREVIS_TRY(bytes, gdtf_bytes(type, show.gobos, label + "/" + name));
    return GdtfEntry{name, std::move(bytes)};
}

// A mesh from previs's frame (Z up) to glTF's (Y up): (x, y, z) -> (x, z, -y).
Mesh y_up(Mesh mesh) {
    for (Vertex& v : mesh.vertices) {
        v.position = {v.position.x, v.position.z, -v.position.y};
        v.normal = {v.normal.x, v.normal.z, -v.normal.y};
    }
    return mesh;
}

pugi::xml_node layer(pugi::xml_node layers, const char* name) {
    pugi::xml_node l = layers.append_child("Layer");
    l.append_attribute("name") = name;
    l.append_attribute("uuid") = uuid_of(std::string("layer:") + name).c_str();
    return l.append_child("ChildList");
}

void text_child(pugi::xml_node parent, const char* name, const std::string& text) {
    parent.append_child(name).append_child(pugi::node_pcdata).set_value(text.c_str());
}

}  // namespace

Result<std::string> mvr_bytes(const Show& show, const std::filesystem::path& show_dir, const std::string& label) {
    std::vector<std::pair<std::string, std::string>> entries;
    std::set<std::string> taken{ascii_lower(kMvrSceneEntry)};

    std::vector<std::string> gdtf_names;
    for (std::size_t t = 0; t < show.rig.types.size(); ++t) {
        PREVIS_TRY(gdtf, gdtf_of(show, t, show_dir, label));
        gdtf_names.push_back(unique_name(gdtf.name, taken));
        entries.emplace_back(gdtf_names.back(), std::move(gdtf.bytes));
    }

    pugi::xml_document document;
    pugi::xml_node declaration = document.append_child(pugi::node_declaration);
    declaration.append_attribute("version") = "1.0";
    declaration.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = document.append_child("GeneralSceneDescription");
    root.append_attribute("verMajor") = 1;
    root.append_attribute("verMinor") = 6;
    root.append_attribute("provider") = "previs";
    pugi::xml_node layers = root.append_child("Scene").append_child("Layers");

    // The venue: one scene object per object, one .glb per mesh however many objects show it.
    pugi::xml_node venue = layer(layers, "Venue");
    std::map<std::size_t, std::string> glb_of;
    for (std::size_t i = 0; i < show.venue.objects.size(); ++i) {
        const VenueObject& object = show.venue.objects[i];
        const Mesh& mesh = show.venue.meshes[object.mesh];
        if (mesh.vertices.empty() || mesh.indices.empty()) continue;
        auto glb = glb_of.find(object.mesh);
        if (glb == glb_of.end()) {
            const Material& material = show.venue.materials[object.material];
            const std::string name = unique_name("mesh-" + std::to_string(object.mesh) + ".glb", taken);
            entries.emplace_back(name, glb_bytes(y_up(mesh), material.albedo, material.roughness));
            glb = glb_of.emplace(object.mesh, name).first;
        }
        pugi::xml_node node = venue.append_child("SceneObject");
        node.append_attribute("name") = object.name.c_str();
        node.append_attribute("uuid") = uuid_of("object:" + std::to_string(i)).c_str();
        // The glb is in Y-up metres; the reader turns it to Z up, so the matrix is the model's.
        text_child(node, "Matrix", matrix_text(object.model));
        node.append_child("Geometries").append_child("Geometry3D").append_attribute("fileName") = glb->second.c_str();
    }

    pugi::xml_node rig = layer(layers, "Rig");
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        const FixtureType& type = show.rig.types[f.type];
        // Where its look points, as a focus point: the first surface of the venue on its beam's axis.
        std::optional<std::string> focus;
        if (i < show.fixture_states.size()) {
            const FixtureState& look = show.fixture_states[i];
            const glm::mat4 head = head_transform(f.position, f.mounting_deg, look.pan_deg, look.tilt_deg);
            if (const auto hit = raycast(show.venue, Ray{glm::vec3(head[3]), -glm::normalize(glm::vec3(head[2]))})) {
                focus = uuid_of("focus:" + std::to_string(f.number));
                pugi::xml_node point = rig.append_child("FocusPoint");
                point.append_attribute("name") = ("Focus " + std::to_string(f.number)).c_str();
                point.append_attribute("uuid") = focus->c_str();
                glm::mat4 at(1.0f);
                at[3] = glm::vec4(hit->point, 1.0f);
                text_child(point, "Matrix", matrix_text(at));
                point.append_child("Geometries");
            }
        }
        pugi::xml_node node = rig.append_child("Fixture");
        node.append_attribute("name") = f.name.c_str();
        node.append_attribute("uuid") = uuid_of("fixture:" + std::to_string(f.number)).c_str();
        glm::mat4 matrix(euler_rotation(f.mounting_deg));
        matrix[3] = glm::vec4(mount_point(type, f.mounting_deg, f.position), 1.0f);
        text_child(node, "Matrix", matrix_text(matrix));
        text_child(node, "GDTFSpec", gdtf_names[f.type]);
        text_child(node, "GDTFMode", f.mode);
        if (focus) text_child(node, "Focus", *focus);
        pugi::xml_node address = node.append_child("Addresses").append_child("Address");
        address.append_attribute("break") = 0;
        address.append_child(pugi::node_pcdata)
            .set_value(std::to_string((f.universe - 1) * kSlotsPerUniverse + f.address).c_str());
        text_child(node, "FixtureID", std::to_string(f.number));
        text_child(node, "FixtureIDNumeric", std::to_string(f.number));
        text_child(node, "UnitNumber", "0");
    }

    std::ostringstream xml;
    document.save(xml, "  ", pugi::format_default, pugi::encoding_utf8);
    entries.insert(entries.begin(), {kMvrSceneEntry, xml.str()});
    return zip_bytes(entries, label);
}

Result<void> save_mvr(const std::filesystem::path& file, const Show& show, const std::filesystem::path& show_dir) {
    PREVIS_TRY(bytes, mvr_bytes(show, show_dir, path_text(file)));
    return write_file_atomic(file, bytes);
}

}  // namespace previs::io
