// The render scale of the window's 3D view: while its picture moves (the camera, a fade, an
// effect, heads slewing, the network), the share of the view's resolution (per side) that holds a
// target frame time; once the motion has stopped for a moment, full resolution again, so the
// still picture is sharp within half a second. Frame times are what the frames drawn took; the
// clock is injected, so a test jumps it.
#pragma once

#include <chrono>
#include <optional>
#include <string_view>

namespace previs {

// The Stage panel's choice: adaptive (lower while moving, full when still), always full, or
// always fast (the moving scale, also when still).
enum class ViewQuality { adaptive, full, fast };
std::string_view view_quality_name(ViewQuality quality);

class RenderScale {
public:
    using Clock = std::chrono::steady_clock;
    using Time = Clock::time_point;

    struct Settings {
        double target_ms = 50.0;  // the frame time held while moving (20 fps)
        float min_scale = 0.1f;   // a hundredth of the pixels: grandMA3's 3D view goes as low
        // Still this long, the view is drawn at full resolution; with that frame's own time it is
        // sharp within half a second of the motion stopping. A pause in a drag shorter than this
        // does not cost a full frame.
        Clock::duration settle = std::chrono::milliseconds(200);
        float max_rise = 1.25f;  // the most the scale grows a frame: a quick frame is no trend yet
    };

    RenderScale() = default;
    explicit RenderScale(Settings settings) : settings_(settings) {}

    // The scale to draw the frame at `now` with, its picture moving or not (view_moved).
    float scale(ViewQuality quality, bool moving, Time now);
    // A frame drawn at `scale` took `frame_ms`: the scale that would have taken the target follows
    // (the cost goes with the pixels, the square of the scale).
    void drawn(float scale, double frame_ms);

    float moving_scale() const { return moving_scale_; }

private:
    Settings settings_;
    float moving_scale_ = 1.0f;
    std::optional<Time> last_motion_;
};

}  // namespace previs
