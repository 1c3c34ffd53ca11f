// The window's command line (previs::parse_command): typed in the Stage panel, or queued from
// `--command` at start. The selection, values, fans, aim and cue verbs run in core
// (previs::run_command, on the show session and the Fixtures panel's selection); the rig edits, the
// files and the view (patch, hang, save, save camera, undo, redo, import, export) here, through the
// same rig edits and saves as the panels, one line a frame once the edit before it is in the show.
#pragma once

#include <deque>
#include <string>

#include "camera_presets_panel.hpp"
#include "cue_panel.hpp"
#include "fixture_panel.hpp"
#include "rig_view.hpp"
#include "show_panel.hpp"

namespace previs::app {

struct CommandLineState {
    std::string typed;
    std::deque<std::string> queued;  // from --command, in order
    std::string message;             // what the last line did, or why not
    bool failed = false;             // the last line was refused
    int refused_queued = 0;          // queued lines refused: the window then exits non-zero
    // Frames left to wait for the field to take the keyboard focus (ctrl+L): the window holds its
    // input meanwhile, so that what is typed right after the shortcut reaches the field.
    int focusing = 0;
};

// What the command line works on: the window's show and the panels' states.
struct CommandTargets {
    ShowSession& session;
    io::SessionFiles& files;
    RigEditor& rig;
    FixturePanelState& fixtures;
    ShowPanelState& show_panel;
    CuePanelState& cues;
    const PlaybackState& output;  // this frame's playback (record, update)
    double t = 0.0;               // the show clock
    Stage::Time now{};
    Camera view{};  // the active view's camera, for `save camera NAME`
};

// The input field and the last line's answer, inside a window the caller opened; ctrl+L puts the
// keyboard focus in the field. A line typed there is reported on stdout (a refused one on stderr)
// as a queued one is, so that a script driving the window sees what it typed.
void command_line_section(CommandLineState& state, const CommandTargets& targets);

// The next queued line, once the rig has no edit waiting to go in (call once a frame). A refused
// line is reported on stderr.
void run_queued_command(CommandLineState& state, const CommandTargets& targets);

}  // namespace previs::app
