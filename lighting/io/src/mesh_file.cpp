#include "previs/io/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace previs::io {

Result<Mesh> load_mesh(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file)) return fail(file.string() + ": mesh file not found");
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        file.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                           aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                           aiProcess_SortByPType);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || scene->mNumMeshes == 0)
        return fail(file.string() + ": cannot read mesh: " +
                    (scene ? std::string("no meshes in file") : importer.GetErrorString()));
    Mesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !in->HasNormals()) continue;
        const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        for (unsigned v = 0; v < in->mNumVertices; ++v) {
            const aiVector3D& p = in->mVertices[v];
            const aiVector3D& n = in->mNormals[v];
            mesh.vertices.push_back({{p.x, p.y, p.z}, {n.x, n.y, n.z}});
        }
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
        }
    }
    if (mesh.indices.empty()) return fail(file.string() + ": cannot read mesh: no triangles in file");
    return mesh;
}

}  // namespace previs::io
