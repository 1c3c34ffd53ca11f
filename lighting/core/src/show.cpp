#include "previs/core/show.hpp"

namespace previs {

Aabb Venue::bounds() const {
    Aabb b;
    for (const VenueObject& o : objects) b.extend(transformed_bounds(meshes[o.mesh].bounds(), o.model));
    return b;
}

std::optional<std::size_t> Show::find_camera(const std::string& name) const {
    for (std::size_t i = 0; i < venue.cameras.size(); ++i)
        if (venue.cameras[i].name == name) return i;
    return std::nullopt;
}

}  // namespace previs
