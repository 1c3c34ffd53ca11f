// Anti-aliasing of the window's still picture: once the view has settled at full resolution
// (RenderScale::settled), its picture gathers samples a part of a pixel apart, one a frame (the
// renderer's progressive accumulation, gl::FrameSettings::progressive_sample), until it holds
// StillSampling::samples; then nothing is drawn until something changes. One a frame keeps the
// window answering: a key or a click waits at most one sample's time, and while the user is at
// work (input within input_rest) no sample is added. The Stage panel's quality decides: adaptive
// and full anti-alias the still picture, fast never does. The clock is injected.
#pragma once

#include <chrono>
#include <optional>

#include "previs/core/render_scale.hpp"

namespace previs {

struct StillSampling {
    int samples = 4;  // the standard 4-sample pattern: edges resolved at every angle
    std::chrono::steady_clock::duration input_rest = std::chrono::milliseconds(300);
};

// The samples the view's picture should hold: `sampling.samples` when it is still (`settled`)
// and the quality anti-aliases, else 1 (a plain picture, as drawn while it moves).
int still_samples(ViewQuality quality, bool settled, const StillSampling& sampling = {});

// Whether a frame in which the view did not change adds a sample to a picture holding `held` of
// `wanted` (still_samples): not when it is complete, nor within input_rest of the last input.
bool add_still_sample(int held, int wanted, std::optional<RenderScale::Time> last_input, RenderScale::Time now,
                      const StillSampling& sampling = {});

}  // namespace previs
