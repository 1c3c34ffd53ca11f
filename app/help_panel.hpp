// The window's help: the keys, the mouse in the view and the command line's verbs (core's own
// list, command_verbs, so the help cannot drift from what the command line reads). Opened by the
// "?" button of the Stage panel, or F1.
#pragma once

namespace previs::app {

struct HelpState {
    bool open = false;
};

// The "?" button (inside a window the caller opened) and F1.
void help_button(HelpState& state);
// The help window, when open.
void help_window(HelpState& state);

}  // namespace previs::app
