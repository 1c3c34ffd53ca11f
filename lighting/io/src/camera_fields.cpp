#include "camera_fields.hpp"

namespace previs::io {

namespace {

Result<Camera> read_camera(const JsonNode& node) {
    PREVIS_CHECK(node.expect_object({"name", "position", "target", "fov"}));
    Camera c;
    PREVIS_TRY(name, node.string("name", kMaxNameBytes));
    PREVIS_TRY(position, node.vec3("position", c.position, kCoordinates));
    PREVIS_TRY(target, node.vec3("target", c.target, kCoordinates));
    PREVIS_TRY(fov, node.number("fov", c.fov_deg, Range::open(0, 180)));
    if (position == target) return std::unexpected(node.error("position and target are the same point"));
    c.name = name;
    c.position = position;
    c.target = target;
    c.fov_deg = fov;
    return c;
}

}  // namespace

Result<std::vector<Camera>> read_cameras(const JsonNode& node) {
    PREVIS_CHECK(node.expect_array());
    std::vector<Camera> cameras;
    for (std::size_t i = 0; i < node.value().size(); ++i) {
        PREVIS_TRY(camera, read_camera(node.element(i)));
        // Cameras are chosen by name (--camera, file names of stills): two of one name
        // would make one unreachable and overwrite its stills.
        for (std::size_t j = 0; j < cameras.size(); ++j)
            if (cameras[j].name == camera.name)
                return std::unexpected(node.element(i).child("name").error(
                    "a second camera named " + in_quotes(camera.name) + " (as cameras[" + std::to_string(j) + "])"));
        cameras.push_back(std::move(camera));
    }
    return cameras;
}

Ordered camera_json(const Camera& camera) {
    return Ordered{{"name", camera.name},
                   {"position", vec3_json(camera.position)},
                   {"target", vec3_json(camera.target)},
                   {"fov", number(camera.fov_deg)}};
}

}  // namespace previs::io
