// Photographic exposure, as Filament defines it: the display value of one cd/m^2 for a camera
// set to EV100 (ISO 100). EV100 6 suits a stage at a few hundred lux. And the light meter: the
// EV100 that renders a luminance as middle grey, the log average of a picture for an automatic
// exposure, and its smoothing over time.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <optional>
#include <span>

namespace previs {

// The range a show's exposure_ev100 takes (docs/show-format.md), and so every EV the window or
// the command line sets.
inline constexpr float kMinEv100 = -10.0f;
inline constexpr float kMaxEv100 = 30.0f;

inline float exposure_from_ev100(float ev100) { return 1.0f / (1.2f * std::exp2(ev100)); }

// Luminance of linear Rec. 709 RGB: cd/m^2 for the renderer's scene values.
inline float luminance(glm::vec3 rgb) { return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z; }

// A reflected-light meter's reading (ISO 100, calibration constant K = 12.5): the EV100 that
// renders `cd_m2` as middle grey, log2(L * 100 / K), held in [kMinEv100, kMaxEv100]. Below
// kMeterFloor it reads the floor.
inline constexpr float kMeterFloor = 1e-4f;  // cd/m^2: far below what house light gives
float ev100_from_luminance(float cd_m2);

// The log average (geometric mean) of the luminances of at least kMeterFloor: what an automatic
// exposure meters. Darker ones (the black beyond the venue, a blackout) are left out, so that
// the empty background does not push the stage into white; none left: nullopt.
std::optional<float> log_average_luminance(std::span<const float> cd_m2);

// What an automatic exposure meters in a frame: the log average luminance of the samples (RGB
// luminance, and illuminance in w, as the renderer's scene target holds them) that the spots
// light, whose illuminance is above twice the house light, so that the dim house light (there to
// keep unlit parts visible) does not set the exposure of a lit stage. Where no spot lights
// anything, of every sample; nullopt where nothing is lit at all.
std::optional<float> metered_luminance(std::span<const glm::vec4> samples, float house_lux);

// An exposure following its target smoothly: `dt_s` later, the share 1 - exp(-dt / time
// constant) of the way from `current` to `target`, so that n steps of dt equal one of n dt and
// the frame rate does not change how fast it adapts.
float adapt_ev100(float current, float target, double dt_s, double time_constant_s);

// The window's automatic exposure: it starts from where the picture is (the show's exposure),
// follows what each frame meters (metered_luminance) at about an eye's quick adaptation, slow
// enough that a strobe hit or a beam crossing the view does not pump the picture, and holds where
// it is when locked or when nothing is lit (a blackout).
struct AutoExposure {
    static constexpr double kAdaptTime_s = 0.5;

    bool on = false;
    bool locked = false;
    float ev100 = 6.0f;

    void start(float from_ev100) {
        on = true;
        locked = false;
        ev100 = from_ev100;
    }
    // The exposure a frame renders with: this one when on, else the show's (nullopt).
    std::optional<float> exposure() const { return on ? std::optional(ev100) : std::nullopt; }
    // A frame `dt_s` after the last metered `samples` (scene values, illuminance in w).
    void follow(std::span<const glm::vec4> samples, float house_lux, double dt_s);
};

}  // namespace previs
