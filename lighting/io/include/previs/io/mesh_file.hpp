// Mesh files (glTF, OBJ, 3DS and the rest of assimp's formats) flattened into one mesh.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "previs/core/mesh.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// All of the file's meshes with their node transforms applied, triangulated, with normals. The
// files it names in turn (a glTF's buffers, an OBJ's materials) are read only inside `folder` (a
// venue's meshes: the venue file's folder); a mesh that names one elsewhere is refused.
Result<Mesh> load_mesh(const std::filesystem::path& file, const std::filesystem::path& folder);
// The same from a file's bytes (a mesh inside a GDTF or MVR archive): `format` is the extension
// assimp picks its reader by ("3ds", "glb"), `label` names the file in messages. Such a mesh must
// hold all of its data: one that names another file is refused, and nothing is read from disk.
Result<Mesh> load_mesh_bytes(std::string_view bytes, const std::string& format, const std::string& label);

}  // namespace previs::io
