// Cameras as venue files and show files hold them (docs/show-format.md, "Venue file" and
// "cameras"): {"name": "foh", "position": [0, -14, 4], "target": [0, 0, 1], "fov": 40}. One reader
// and one writer, so that a camera saved with the show reads as it would from the venue file.
#pragma once

#include <vector>

#include "json_reader.hpp"
#include "json_writer.hpp"
#include "previs/core/camera.hpp"

namespace previs::io {

// The array of cameras at `node`, each checked (fov in (0, 180), position and target within the
// coordinates and apart); a name given twice is refused, naming the first.
Result<std::vector<Camera>> read_cameras(const JsonNode& node);

// One camera, its fields in the order read_cameras documents them.
Ordered camera_json(const Camera& camera);

}  // namespace previs::io
