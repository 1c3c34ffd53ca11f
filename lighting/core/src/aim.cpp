#include "previs/core/aim.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace previs {

namespace {

// The base's rotation as head_transform composes it: Rz * Ry * Rx of the mounting.
glm::dmat3 base_rotation(const glm::vec3& mounting_deg) {
    glm::dmat4 m(1.0);
    m = glm::rotate(m, glm::radians(double(mounting_deg.z)), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(double(mounting_deg.y)), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(double(mounting_deg.x)), glm::dvec3(1, 0, 0));
    return glm::dmat3(m);
}

// Below this sine of the tilt the target lies on the pan axis, where any pan does.
constexpr double kOnPanAxis = 1e-9;
// Slack on the range limits, so that a solution on a limit survives rounding.
constexpr double kLimitSlack = 1e-6;

}  // namespace

std::optional<PanTilt> aim_at(const Fixture& fixture, const FixtureType& type, const glm::vec3& target,
                              const PanTilt& current) {
    const glm::dvec3 offset = glm::dvec3(target) - glm::dvec3(fixture.position);
    const double distance = glm::length(offset);
    if (!(distance > 1e-9)) return std::nullopt;
    // In the base frame the beam at (pan, tilt) is (-sin pan sin tilt, cos pan sin tilt, -cos tilt).
    const glm::dvec3 d = glm::transpose(base_rotation(fixture.mounting_deg)) * (offset / distance);
    const double sin_tilt = std::hypot(d.x, d.y);
    const double tilt = glm::degrees(std::atan2(sin_tilt, -d.z));  // 0..180
    const double half_pan = 0.5 * double(type.pan_range_deg);
    const double half_tilt = 0.5 * double(type.tilt_range_deg);
    const double pan_speed = std::max(double(type.pan_speed_deg_s), 1e-9);
    const double tilt_speed = std::max(double(type.tilt_speed_deg_s), 1e-9);

    struct Candidate {
        double pan, tilt, time, travel;
    };
    std::optional<Candidate> best;
    const auto consider = [&](double pan, double t) {
        if (std::abs(pan) > half_pan + kLimitSlack || std::abs(t) > half_tilt + kLimitSlack) return;
        pan = std::clamp(pan, -half_pan, half_pan);
        t = std::clamp(t, -half_tilt, half_tilt);
        const double dpan = std::abs(pan - double(current.pan_deg));
        const double dtilt = std::abs(t - double(current.tilt_deg));
        // Time to get there (both axes move at once), then total travel to break ties.
        const Candidate c{pan, t, std::max(dpan / pan_speed, dtilt / tilt_speed), dpan + dtilt};
        if (!best || c.time < best->time || (c.time == best->time && c.travel < best->travel)) best = c;
    };

    if (sin_tilt < kOnPanAxis) {
        // Straight along the pan axis: keep the current pan, as near as the range allows.
        const double pan = std::clamp(double(current.pan_deg), -half_pan, half_pan);
        consider(pan, tilt);
        consider(pan, -tilt);
    } else {
        const double pan0 = glm::degrees(std::atan2(-d.x, d.y));  // -180..180
        // Every pan + k * 360 with tilt, and pan + 180 + k * 360 with -tilt, inside the range.
        const int k_max = int(std::ceil((half_pan + 360.0) / 360.0));
        for (int k = -k_max; k <= k_max; ++k) {
            consider(pan0 + 360.0 * k, tilt);
            consider(pan0 + 180.0 + 360.0 * k, -tilt);
        }
    }
    if (!best) return std::nullopt;
    return PanTilt{float(best->pan), float(best->tilt)};
}

PanTilt follow(const PanTilt& current, const PanTilt& target, const FixtureType& type, float dt_s) {
    assert(dt_s >= 0.0f);
    const auto step = [dt_s](float from, float to, float speed) {
        const float reach = std::max(speed, 0.0f) * dt_s;
        const float delta = to - from;
        if (std::abs(delta) <= reach) return to;
        return from + std::copysign(reach, delta);
    };
    return PanTilt{step(current.pan_deg, target.pan_deg, type.pan_speed_deg_s),
                   step(current.tilt_deg, target.tilt_deg, type.tilt_speed_deg_s)};
}

}  // namespace previs
