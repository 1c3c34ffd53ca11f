// The window's Presets tab: per feature a pool of preset buttons (a click applies the preset to
// the selection), "store" for the programmer's values of the feature for the selection (per
// fixture or per fixture type), a name, delete. Thin: every edit is a ShowSession call.
#pragma once

#include <string>

#include "fixture_panel.hpp"
#include "previs/core/show_session.hpp"

namespace previs::app {

struct PresetPanelState {
    Feature feature = Feature::position;  // the pool shown
    int number = 1;                       // the preset "store", rename and delete act on
    bool per_type = false;                // store one value per fixture type
    std::string name;                     // as it is typed
    std::string message;                  // the last refusal or what was done
};

// Inside a window the caller opened.
void preset_panel(ShowSession& session, const FixturePanelState& fixtures, PresetPanelState& state, Stage::Time now);

}  // namespace previs::app
