#include "previs/io/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <cmath>

#include "input.hpp"
#include "inside_folder.hpp"

namespace previs::io {

namespace {

// A scanned venue is a few million triangles; assimp holds a whole file in memory several times.
constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t(256) << 20;
constexpr std::size_t kMaxVertices = std::size_t(1) << 22;
constexpr std::size_t kMaxTriangles = std::size_t(1) << 23;
// In the file's own units, which may be millimetres: a kilometre of them.
constexpr float kMaxCoordinate = 1e6f;

bool finite_within(const aiVector3D& v, float bound) {
    return std::abs(v.x) <= bound && std::abs(v.y) <= bound && std::abs(v.z) <= bound;  // false for NaN
}

std::string vector_text(const aiVector3D& v) {
    return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

// assimp's file access, confined by the path rule (inside_folder.hpp): the files a mesh names in
// turn (a glTF's buffers, an OBJ's materials) open only inside `folder`; without one (a mesh from
// an archive's bytes, which assimp reads through a wrapper of this) none do.
class ConfinedFiles : public Assimp::DefaultIOSystem {
public:
    explicit ConfinedFiles(std::filesystem::path folder) : folder_(std::move(folder)) {}

    bool Exists(const char* file) const override { return allowed(file) && DefaultIOSystem::Exists(file); }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        return allowed(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
    }
    // The first file refused, as assimp named it; empty where none was.
    const std::string& refused() const { return refused_; }

private:
    bool allowed(const char* file) const {
        if (!folder_.empty() && is_inside(folder_, file)) return true;
        if (refused_.empty()) refused_ = file;
        return false;
    }

    std::filesystem::path folder_;
    mutable std::string refused_;
};

constexpr unsigned kSteps = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                            aiProcess_PreTransformVertices | aiProcess_SortByPType;

// The scene's triangles, bounded and checked; `label` names the file in messages.
Result<Mesh> flatten(const aiScene* scene, const Assimp::Importer& importer, const std::string& label) {
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0)
        return fail(label + ": cannot read mesh: " +
                    (scene ? std::string("no meshes in file") : one_line(importer.GetErrorString())));
    std::size_t vertices = 0, triangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        vertices += scene->mMeshes[m]->mNumVertices;
        triangles += scene->mMeshes[m]->mNumFaces;
    }
    if (vertices > kMaxVertices || triangles > kMaxTriangles)
        return fail(label + ": mesh of " + std::to_string(vertices) + " vertices and " + std::to_string(triangles) +
                    " triangles is larger than " + std::to_string(kMaxVertices) + " vertices and " +
                    std::to_string(kMaxTriangles) + " triangles");
    Mesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !in->HasNormals()) continue;
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (unsigned v = 0; v < in->mNumVertices; ++v) {
            const aiVector3D& p = in->mVertices[v];
            if (!finite_within(p, kMaxCoordinate))
                return fail(label + ": vertex " + vector_text(p) + " is not a finite point within 1e6 of the origin");
            const aiVector3D& n = in->mNormals[v];
            if (!finite_within(n, 2.0f)) return fail(label + ": normal " + vector_text(n) + " is not finite");
            mesh.vertices.push_back({{p.x, p.y, p.z}, {n.x, n.y, n.z}});
        }
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
        }
    }
    if (mesh.indices.empty()) return fail(label + ": cannot read mesh: no triangles in file");
    return mesh;
}

}  // namespace

Result<Mesh> load_mesh(const std::filesystem::path& file, const std::filesystem::path& folder) {
    PREVIS_CHECK(check_input_file(file, "mesh file", kMaxMeshBytes, "mesh file not found"));
    const std::filesystem::path root = folder.empty() ? "." : folder;
    Assimp::Importer importer;
    auto* files = new ConfinedFiles(root);  // the importer owns it
    importer.SetIOHandler(files);
    const aiScene* scene = importer.ReadFile(file.string(), kSteps);
    if (!files->refused().empty())
        return fail(path_text(file) + ": names the file \"" + excerpt(files->refused(), 200) +
                    "\", outside the folder " + path_text(root));
    return flatten(scene, importer, path_text(file));
}

Result<Mesh> load_mesh_bytes(std::string_view bytes, const std::string& format, const std::string& label) {
    if (bytes.size() > kMaxMeshBytes)
        return fail(label + ": too large: " + std::to_string(bytes.size()) + " bytes, more than the " +
                    std::to_string(kMaxMeshBytes) + " a mesh file may have");
    Assimp::Importer importer;
    auto* files = new ConfinedFiles({});  // the importer owns it
    importer.SetIOHandler(files);
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), kSteps, format.c_str());
    if (!files->refused().empty())
        return fail(label + ": names the file \"" + excerpt(files->refused(), 200) +
                    "\": a mesh inside an archive must hold all of its data (a .glb, a .3ds)");
    return flatten(scene, importer, label);
}

}  // namespace previs::io
