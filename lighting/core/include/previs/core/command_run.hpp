// Carrying out a command line (command_line.hpp) on a show session: the one implementation behind
// the window's command line, `--command` and the tests. The selection, the programmer's values,
// fans, aim and the cue verbs run here, against the ShowSession; the verbs that need the window's
// files or its rig edits (patch, hang, save, undo, redo, import, export) go to the caller's
// `WindowVerbs`, with the line's selection.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "previs/core/command_line.hpp"
#include "previs/core/selection.hpp"
#include "previs/core/show_session.hpp"

namespace previs {

// What a line works on.
struct CommandContext {
    ShowSession& session;
    std::vector<CellRef>& selection;  // the current selection, in its order
    const PlaybackState& output;      // this frame's playback (what record adds to, what update updates)
    double t = 0.0;                   // the show clock (playback's events)
    Stage::Time now{};                // the stage's clock
};

// Whether `command` runs in core (run_command), or is the window's.
bool runs_in_core(const Command& command);

// The window's verbs, given the line's selection: what one did, or why not.
using WindowVerbs = std::function<Result<std::string>(const Command& command, std::span<const CellRef> selection)>;

// `line` carried out: its selection resolved against the current one, then its command run on that
// selection (a window verb through `window`; none: refused). What it did ("selected 4 fixtures",
// "set Dimmer on 4 fixtures", "recorded cue 5"), or why not in one line, changing nothing: the
// selection becomes the current one only when the whole line was carried out. A change of the
// programmer or the cue list is one undoable edit (ShowSession::commit). Values out of a fixture's
// range are refused naming the fixture ("pan: 300 is out of range [-270, 270] for fixture 101");
// a fixture whose type lacks what is set (a PAR's pan, a colour slot its wheel lacks) is passed
// over, and a value no selected fixture takes is refused ("gobo: no selected fixture has a slot
// \"Star\"").
Result<std::string> run_command(const CommandLine& line, CommandContext& context, const WindowVerbs& window = {});

// A values, fan or aim command on `selection` through the programmer at `now`, as run_command
// carries it out, without the undo step (the panels' edits are committed by the window): what it
// did, or why not, changing nothing. Other commands are refused.
Result<std::string> program(const Show& show, Stage& stage, std::span<const CellRef> selection, const Command& command,
                            Stage::Time now);

}  // namespace previs
