#include "previs/core/timeline.hpp"

#include <algorithm>
#include <cassert>

namespace previs {

namespace {

// When everything cue `cue` starts is complete, counting a move in black: that starts when the
// intensity fade is complete and takes the cue's longest other fade.
double complete_after(const CueList& list, const Cue& cue) {
    double end = cue.duration_s();
    if (list.move_in_black) {
        double moves = 0.0;
        for (ParamGroup g : {ParamGroup::position, ParamGroup::color, ParamGroup::beam})
            moves = std::max(moves, cue.timing_of(g).fade_s);
        end = std::max(end, cue.timing_of(ParamGroup::intensity).end_s() + moves);
    }
    return end;
}

}  // namespace

Timeline replay_timeline(const CueList& list, std::size_t from, std::size_t to, double hold_s) {
    assert(from <= to && to < list.cues.size());
    Timeline timeline;
    double at = 0.0;
    // The run from the top up to `from`, by the rule below.
    for (std::size_t k = 0; k < from; ++k) {
        const Cue& cue = list.cues[k];
        timeline.clock_s += cue.follow_s ? *cue.follow_s : complete_after(list, cue) + hold_s;
    }
    if (from == 0) {
        timeline.events.push_back({at, PlaybackAction::go_to, list.cues[from].number});
    } else {
        timeline.starts_after = list.cues[from - 1].number;
        timeline.events.push_back({at, PlaybackAction::jump_to, *timeline.starts_after});
        timeline.events.push_back({at, PlaybackAction::go, {}});
    }
    for (std::size_t k = from;; ++k) {
        const Cue& cue = list.cues[k];
        const double done = at + complete_after(list, cue) + hold_s;
        if (k == to) {
            timeline.end_s = cue.follow_s ? std::min(done, at + *cue.follow_s) : done;
            return timeline;
        }
        if (cue.follow_s) {
            at += *cue.follow_s;  // playback GOes by itself
        } else {
            at = done;
            timeline.events.push_back({at, PlaybackAction::go, {}});
        }
    }
}

StillMoment still_moment(const CueList& list, std::size_t cue) {
    assert(cue < list.cues.size());
    StillMoment moment{list, {{0.0, PlaybackAction::go_to, list.cues[cue].number}}, 0.0};
    for (Cue& c : moment.list.cues) c.follow_s.reset();
    moment.time_s = complete_after(list, list.cues[cue]);
    return moment;
}

}  // namespace previs
