#include "previs/core/saved_camera.hpp"

#include <algorithm>

#include "previs/core/text.hpp"

namespace previs {

namespace {

auto saved_named(Show& show, std::string_view name) {
    return std::ranges::find_if(show.saved_cameras, [&](const Camera& c) { return c.name == name; });
}

bool venue_has(const Show& show, std::string_view name) {
    return std::ranges::any_of(show.venue.cameras, [&](const Camera& c) { return c.name == name; });
}

}  // namespace

Result<void> save_camera(Show& show, Camera camera) {
    if (camera.name.empty()) return fail("save camera: expected a camera name");
    if (auto ok = check_name("save camera: name", camera.name); !ok) return ok;
    if (venue_has(show, camera.name))
        return fail("save camera: " + in_quotes(camera.name) +
                    " is a camera of the venue file, which the show does not change; give another name");
    if (const auto it = saved_named(show, camera.name); it != show.saved_cameras.end()) *it = std::move(camera);
    else show.saved_cameras.push_back(std::move(camera));
    return {};
}

Result<void> delete_saved_camera(Show& show, std::string_view name) {
    const auto it = saved_named(show, name);
    if (it == show.saved_cameras.end()) {
        if (venue_has(show, name))
            return fail("delete camera: " + in_quotes(name) + " is a camera of the venue file, not of the show");
        return fail("delete camera: no saved camera " + in_quotes(name));
    }
    show.saved_cameras.erase(it);
    return {};
}

}  // namespace previs
