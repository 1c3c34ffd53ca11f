#include "previs/core/panel_refresh.hpp"

namespace previs {

bool PanelRefresh::paint(Time now, bool changed, bool views_drawn, std::optional<Time> last_input) {
    stale_ |= changed;
    if (!stale_) return false;
    const bool recent_input = last_input && now - *last_input < settings_.after_input;
    const bool too_soon = painted_ && now - *painted_ < settings_.interval;
    if (views_drawn && too_soon && !recent_input) return false;
    painted(now);
    return true;
}

void PanelRefresh::painted(Time now) {
    stale_ = false;
    painted_ = now;
}

}  // namespace previs
