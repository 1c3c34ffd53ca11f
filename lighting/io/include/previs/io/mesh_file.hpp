// Mesh files (glTF, OBJ, 3DS and the rest of assimp's formats) flattened into one mesh.
#pragma once

#include <filesystem>

#include "previs/core/mesh.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// All of the file's meshes with their node transforms applied, triangulated, with normals.
Result<Mesh> load_mesh(const std::filesystem::path& file);

}  // namespace previs::io
