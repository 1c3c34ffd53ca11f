// The window's Groups tab: store the selection as a numbered group, name it, select a group, move
// its members up and down (the order fans and effects follow), delete it. Thin: every edit is a
// ShowSession call.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fixture_panel.hpp"
#include "previs/core/show_session.hpp"

namespace previs::app {

struct GroupPanelState {
    int number = 1;           // the group "store" stores
    std::optional<int> open;  // the group whose members are listed
    std::string name;         // the open group's name as it is typed
    std::string message;      // the last refusal or what was done
};

// Inside a window the caller opened.
void group_panel(ShowSession& session, FixturePanelState& fixtures, GroupPanelState& state, Stage::Time now);

}  // namespace previs::app
