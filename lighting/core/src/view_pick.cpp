#include "previs/core/view_pick.hpp"

#include "previs/core/aim.hpp"

namespace previs {

std::optional<std::size_t> pick_fixture(const Rig& rig, const Ray& ray) {
    std::optional<std::size_t> nearest;
    float nearest_distance = 0.0f;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        const float radius = 0.5f * rig.types[f.type].body_size.z;
        if (const auto t = ray_sphere(ray, f.position, radius); t && (!nearest || *t < nearest_distance)) {
            nearest = i;
            nearest_distance = *t;
        }
    }
    return nearest;
}

void aim_programmer(const Show& show, Stage& stage, std::span<const std::size_t> selection, const glm::vec3& point,
                    Stage::Time now) {
    for (const std::size_t i : selection) {
        FixtureState s = stage.resolve(i, now);
        const Fixture& f = show.rig.fixtures[i];
        if (const auto pt = aim_at(f, show.rig.types[f.type], point, {s.pan_deg, s.tilt_deg})) {
            s.pan_deg = pt->pan_deg;
            s.tilt_deg = pt->tilt_deg;
            stage.set(Source::programmer, i, param_bit(Param::Pan) | param_bit(Param::Tilt), s, now);
        }
    }
}

}  // namespace previs
