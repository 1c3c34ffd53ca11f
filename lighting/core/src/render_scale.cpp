#include "previs/core/render_scale.hpp"

#include <algorithm>
#include <cmath>

namespace previs {

std::string_view view_quality_name(ViewQuality quality) {
    switch (quality) {
        case ViewQuality::adaptive: return "adaptive";
        case ViewQuality::full: return "full";
        case ViewQuality::fast: return "fast";
    }
    return "adaptive";
}

float RenderScale::scale(ViewQuality quality, bool moving, Time now) {
    if (moving) last_motion_ = now;
    switch (quality) {
        case ViewQuality::full: return 1.0f;
        case ViewQuality::fast: return moving_scale_;
        case ViewQuality::adaptive: break;
    }
    return settled(now) ? 1.0f : moving_scale_;
}

bool RenderScale::settled(Time now) const { return !last_motion_ || now - *last_motion_ >= settings_.settle; }

void RenderScale::drawn(float scale, double frame_ms) {
    if (!(frame_ms > 0.0) || !(scale > 0.0f)) return;
    const float fit = scale * float(std::sqrt(settings_.aim * settings_.target_ms / frame_ms));
    moving_scale_ = std::clamp(std::min(fit, moving_scale_ * settings_.max_rise), settings_.min_scale, 1.0f);
}

int air_scale_for(float scale) {
    if (!(scale < 1.0f)) return 2;
    return std::clamp(int(std::floor(scale / kMinAirShare + 1e-4f)), 2, 4);
}

float shadow_share_for(float scale) {
    if (!(scale < 1.0f)) return 1.0f;
    float share = 1.0f;
    while (share * 0.5f >= scale && share * 0.5f >= kMinShadowShare) share *= 0.5f;
    return share;
}

}  // namespace previs
