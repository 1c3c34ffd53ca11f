// A mesh as a binary glTF 2.0 file (.glb): one primitive, positions, normals and 32-bit indices,
// one material of the given colour, for the geometry an MVR export carries. The mesh is written
// as given: glTF's frame (metres, Y up) is the caller's.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "previs/core/mesh.hpp"

namespace previs::io {

std::string glb_bytes(const Mesh& mesh, const glm::vec3& albedo, float roughness);

}  // namespace previs::io
