// The air of the venue: haze as a participating medium, for the renderer's single scattering
// (docs/show-format.md, "atmosphere"). A designer sets haze in percent; the renderer sees a
// scattering coefficient in 1/m, a Henyey-Greenstein phase function and the extinction.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <span>

#include "previs/core/bounds.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/spot.hpp"

namespace previs {

struct Show;

// 100 % haze scatters this much: 0.1 per metre, a meteorological visibility (3.912 / extinction)
// of about 37 m, the thick haze of a concert just after the hazer ran. The percent maps on it
// linearly, as a hazer's output does on the density it holds a room at.
inline constexpr float kScatteringAtFullHaze_per_m = 0.1f;

// The ranges the show file accepts.
inline constexpr float kMaxHazePercent = 100.0f;
// What a hazer of the usual class holds a venue at with output and fan at full, where its file
// gives no figure (GDTF has none): the built-in hazer's estimate.
inline constexpr float kTypicalHazerPercent = 40.0f;
inline constexpr float kMaxAnisotropy = 0.95f;  // |g|; beyond it the lobe is a numerical spike
inline constexpr float kMinScatteringAlbedo = 0.05f;

struct Atmosphere {
    float haze_percent = 0.0f;        // 0 = clear air, 100 = kScatteringAtFullHaze_per_m
    float anisotropy = 0.7f;          // Henyey-Greenstein g: glycol haze droplets scatter forward
    float scattering_albedo = 0.95f;  // scattering / extinction: haze absorbs little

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

// With its fan off a hazer still puts out haze, but about half of it pools by the machine
// instead of filling the venue: it counts for this share of what it gives with the fan at full.
inline constexpr float kStillAirHazeShare = 0.5f;

// What one hazer adds to the venue's haze, in percent: its type's haze_percent x output x
// (kStillAirHazeShare + (1 - kStillAirHazeShare) x fan), output and fan held in [0, 1]. The haze
// is modelled as uniform in the venue and steady: how it spreads and settles over time is not.
float hazer_haze_percent(const FixtureType& type, const FixtureState& state);

// The air a frame's renderer sees: the show's atmosphere plus what the hazers among the rig's
// fixtures (in `states`, one per rig fixture; types with a haze_percent of 0 add nothing) put
// into it, the sum held at most kMaxHazePercent. Anisotropy and albedo stay the show's.
Atmosphere frame_atmosphere(const Show& show, std::span<const FixtureState> states);

// The air a frame is drawn in, the one choice every output makes: the frame's own (the show's and
// its hazers', frame_atmosphere), or `haze_percent` of haze in all whatever the show and its hazers
// hold (--haze: a reviewer asking for 30 % sees 30 %; the window's haze unticked: 0, clear air).
// The show's phase function stays.
Atmosphere drawn_atmosphere(const Atmosphere& frame, std::optional<float> haze_percent);

// The box the air fills, and the beams' and the cameras' near and far planes with it: the venue's
// bounds grown to hold every lit spot's lens and the floor under it (z = 0, or the venue's bottom
// where that is lower). A rig without a venue around it (an MVR of a lighting plot: a floor
// plane and the fixtures above it) keeps its beams in the air from the lens down. A dark spot
// has no beam to hold: it changes nothing (a rig of thousands out of view draws as without them).
Aabb air_bounds(const Aabb& venue, std::span<const Spot> spots);

}  // namespace previs
