// The render scale of the window's 3D view: while its picture moves (the camera, a fade, an
// effect, heads slewing, the network), the share of the view's resolution (per side) that holds a
// target frame time, and the air (haze) at a lower scale of its own; once the motion has stopped
// for a moment, full resolution again, so the still picture is sharp within half a second. Frame
// times are what the frames drawn took; the clock is injected, so a test jumps it.
#pragma once

#include <chrono>
#include <cstddef>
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
        // The share of the target the moving frames aim at: on a shared machine the frames scatter
        // about their mean (bench --window: p95 1.3-1.5x the median on 2 loaded cores), and the
        // target is what most of them must hold.
        double aim = 0.8;
        float min_scale = 0.1f;  // a hundredth of the pixels: grandMA3's 3D view goes as low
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
    // Whether the picture has been still for the settle time at `now` (or never moved): what
    // adaptive quality draws at full resolution, and where anti-aliasing may add samples.
    bool settled(Time now) const;

private:
    Settings settings_;
    float moving_scale_ = 1.0f;
    std::optional<Time> last_motion_;
};

// Full pixels per air pixel, a side (gl::FrameSettings::air_scale), for a frame at `scale`: at
// full resolution 2, as every headless command draws it; below, the air's pixels are cut before
// the surfaces' (the beams in haze are soft, and the haze pass's cost goes with its pixels), down
// to a quarter a side, while the air keeps at least kMinAirShare of the view's side.
inline constexpr float kMinAirShare = 0.05f;
int air_scale_for(float scale);

// The share of a shadow map's side (gl::FrameSettings::shadow_share) that the maps of moving
// heads are drawn at in a frame at `scale`: grandMA3's "light scale". A fade's heads move every
// frame, and at full size their maps cost more than the rest of a small frame (the demo's 27 at
// 1024 x 1024: ~120 ms on llvmpipe, ~42 at 512, ~14 at 256, ~8 at 128). The render scale rounded
// up to a power of two, from an eighth: a moving shadow's edge stays about as fine as the
// picture's pixels; at full resolution 1, so the still picture's maps are whole again.
inline constexpr float kMinShadowShare = 0.125f;
float shadow_share_for(float scale);

// The texels of whole shadow maps redrawn a frame while the picture, still, waits for the settle
// time (gl::Renderer::refine_shadows): four of the demo's 1024 x 1024 maps, ~18 ms on llvmpipe, so
// that the 27 a fade left coarse are whole again in the settle time's frames, and the still frame
// costs no more than before.
inline constexpr std::size_t kShadowRefineTexels = std::size_t(4) * 1024 * 1024;

}  // namespace previs
