#include "previs/core/show.hpp"

#include <cassert>

#include "previs/core/cell_spots.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/light_count.hpp"

namespace previs {

Aabb Venue::bounds() const {
    Aabb b;
    for (const VenueObject& o : objects) b.extend(transformed_bounds(meshes[o.mesh].bounds(), o.model));
    return b;
}

std::vector<Camera> Show::cameras() const {
    std::vector<Camera> all = venue.cameras;
    all.insert(all.end(), saved_cameras.begin(), saved_cameras.end());
    return all;
}

const Camera& Show::camera(std::size_t index) const {
    assert(index < camera_count());
    return index < venue.cameras.size() ? venue.cameras[index] : saved_cameras[index - venue.cameras.size()];
}

std::optional<std::size_t> Show::find_camera(const std::string& name) const {
    for (std::size_t i = 0; i < camera_count(); ++i)
        if (camera(i).name == name) return i;
    return std::nullopt;
}

std::optional<std::size_t> Show::find_gobo(const std::string& name) const {
    for (std::size_t i = 0; i < gobos.size(); ++i)
        if (gobos[i].name == name) return i;
    return std::nullopt;
}

std::vector<Spot> frame_spots(const Show& show, double time_s, double exposure_s) {
    return frame_spots(show, show.fixture_states, time_s, exposure_s);
}

std::vector<Spot> frame_spots(const Show& show, std::span<const FixtureState> states, double time_s,
                              double exposure_s) {
    assert(states.size() == show.rig.fixtures.size());
    std::vector<Spot> spots;
    spots.reserve(light_count(show.rig));
    const GoboLookup lookup = [&show](const std::string& name) { return show.find_gobo(name); };
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        const FixtureType& type = show.rig.types[f.type];
        append_cell_spots(fixture_spot(f, type, states[i], time_s, exposure_s, lookup), f, type, states[i], spots);
    }
    return spots;
}

}  // namespace previs
