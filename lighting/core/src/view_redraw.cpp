#include "previs/core/view_redraw.hpp"

#include <cmath>

namespace previs {

namespace {

bool same_camera(const Camera& a, const Camera& b) {
    return a.position == b.position && a.target == b.target && a.fov_deg == b.fov_deg;
}

}  // namespace

bool view_moved(const ViewKey& before, const ViewKey& now) {
    return !same_camera(before.camera, now.camera) || before.mode != now.mode || before.debug_spot != now.debug_spot ||
           before.loads != now.loads || !(before.air == now.air) || before.spots != now.spots ||
           std::abs(before.exposure_ev100 - now.exposure_ev100) >= kRedrawExposureStep;
}

bool view_changed(const std::optional<ViewKey>& drawn, const ViewKey& now) {
    if (!drawn) return true;
    return drawn->origin != now.origin || drawn->size != now.size || drawn->render_size != now.render_size ||
           view_moved(*drawn, now);
}

}  // namespace previs
