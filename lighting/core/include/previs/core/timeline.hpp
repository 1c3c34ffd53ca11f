// The timeline a replay plays unattended, and the moment a still shows: cue playback events laid
// out in time, so that headless sequences and stills are pure functions of the cue list.
#pragma once

#include <cstddef>
#include <optional>

#include "previs/core/playback.hpp"

namespace previs {

struct Timeline {
    std::vector<PlaybackEvent> events;
    double end_s = 0.0;  // when the last cue's fades are complete and its hold has passed
    // The cue whose end state the stage starts in, every head settled there: the one before
    // `from`, as a run from the top has it when `from` starts. nullopt from the first cue: the
    // show's look.
    std::optional<CueNumber> starts_after;
    // The show clock at t = 0 (gobo spin, strobe and shake read it): when `from` starts in a run
    // from the top, so that every frame of a replay from a later cue is the one a whole run has.
    double clock_s = 0.0;
};

// Cue `from` at t = 0: from the top a GO to it; after it, cue from-1's end state (a jump to it, its
// fades done, tracking and moves in black included) and a GO from there. Each next cue up to `to`
// (indices into list.cues, from <= to) GOes once the previous cue's fades are complete and `hold_s`
// has passed, unless the previous cue follows on by itself (its follow then sets the time). Ends
// `hold_s` after cue `to` completes, or when a follow of cue `to` would leave it.
Timeline replay_timeline(const CueList& list, std::size_t from, std::size_t to, double hold_s);

// A still of cue `cue`: the list without its follows (a still shows the cue, not the next one),
// and the time at which, gone to at t = 0, every fade of the cue is complete.
struct StillMoment {
    CueList list;
    std::vector<PlaybackEvent> events;
    double time_s = 0.0;
};
StillMoment still_moment(const CueList& list, std::size_t cue);

}  // namespace previs
