// What a click in a 3D view does to the rig, apart from the window that reports it: the fixture
// whose body the click's ray meets first, and the selection aimed at the point on stage it meets.
#pragma once

#include <optional>
#include <span>

#include "previs/core/raycast.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"

namespace previs {

// The fixture whose body (a sphere of half its type's body height about its position) `ray`
// meets nearest; nullopt when it meets none.
std::optional<std::size_t> pick_fixture(const Rig& rig, const Ray& ray);

// Each of `selection` (rig indices) aimed at `point` through the programmer, from where it points
// now (aim_at's nearer solution); a fixture that cannot reach the point is left as it is.
void aim_programmer(const Show& show, Stage& stage, std::span<const std::size_t> selection, const glm::vec3& point,
                    Stage::Time now);

}  // namespace previs
