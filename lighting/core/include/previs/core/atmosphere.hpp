// The air of the venue: haze as a participating medium, for the renderer's single scattering
// (docs/show-format.md, "atmosphere"). A designer sets haze in percent; the renderer sees a
// scattering coefficient in 1/m, a Henyey-Greenstein phase function and the extinction.
#pragma once

#include <cmath>
#include <numbers>
#include <span>

#include "previs/core/fixture_state.hpp"

namespace previs {

struct Show;

// 100 % haze scatters this much: 0.1 per metre, a meteorological visibility (3.912 / extinction)
// of about 37 m, the thick haze of a concert just after the hazer ran. The percent maps on it
// linearly, as a hazer's output does on the density it holds a room at.
inline constexpr float kScatteringAtFullHaze_per_m = 0.1f;

// The ranges the show file accepts.
inline constexpr float kMaxHazePercent = 100.0f;
inline constexpr float kMaxAnisotropy = 0.95f;     // |g|; beyond it the lobe is a numerical spike
inline constexpr float kMinScatteringAlbedo = 0.05f;

struct Atmosphere {
    float haze_percent = 0.0f;       // 0 = clear air, 100 = kScatteringAtFullHaze_per_m
    float anisotropy = 0.7f;         // Henyey-Greenstein g: glycol haze droplets scatter forward
    float scattering_albedo = 0.95f; // scattering / extinction: haze absorbs little

    float scattering_per_m() const { return haze_percent / 100.0f * kScatteringAtFullHaze_per_m; }
    float extinction_per_m() const { return scattering_per_m() / scattering_albedo; }
    bool clear() const { return !(haze_percent > 0.0f); }

    bool operator==(const Atmosphere&) const = default;
};

// Henyey-Greenstein phase function (1/sr) for the cosine of the scattering angle (0 = light
// going on straight through the point to the eye): integrates to 1 over the sphere.
inline float henyey_greenstein(float g, float cos_theta) {
    const float d = 1.0f + g * g - 2.0f * g * cos_theta;
    return (1.0f - g * g) / (4.0f * std::numbers::pi_v<float> * d * std::sqrt(d));
}

// The air a frame's renderer sees: the show's atmosphere plus what the hazers among the rig's
// fixtures (in `states`, one per rig fixture) put into it, held at most kMaxHazePercent.
Atmosphere frame_atmosphere(const Show& show, std::span<const FixtureState> states);

}  // namespace previs
