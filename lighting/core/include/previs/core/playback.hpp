// Cue playback: GO, BACK, GOTO and RELEASE on a timeline. The output at time t is a pure function
// of the cue list, the events and the show's look, so any moment renders exactly (a still of cue
// 7 at t = 2.5 s, frame k of a replay at k / fps).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "previs/core/cue.hpp"

namespace previs {

// jump_to: a GOTO in time 0 (every fade and delay of the cue 0), as a console goes to a cue it has
// just recorded: the stage shows that look at once.
enum class PlaybackAction { go, back, go_to, jump_to, release };

struct PlaybackEvent {
    double time_s = 0.0;
    PlaybackAction action = PlaybackAction::go;
    CueNumber cue;  // go_to and jump_to only
};

// A cue whose fades are running at t, for the UI: progress 0..1 over its duration.
struct RunningCue {
    std::size_t cue = 0;
    double progress = 0.0;
};

struct PlaybackState {
    std::optional<std::size_t> current;  // the cue last gone to; nullopt before a GO or after RELEASE
    std::vector<ParamSet> params;        // per rig fixture: what playback holds
    std::vector<FixtureState> values;    // per rig fixture
    std::vector<RunningCue> running;     // oldest first
    std::optional<double> follow_at_s;   // when the pending follow will GO
    // The cues' effects on stage at t, by when they started: those the current cue runs
    // (cue_effects) and those still fading out. FrameStep applies them (apply_effects).
    std::vector<RunningEffect> effects;
};

// The playback at time t after `events` (in time order; those after t are ignored), with the
// follows they lead to. Continuous parameters interpolate (pan and tilt in degrees, colour in
// linear RGB); discrete ones (wheel slots, prism in or out, shutter mode) snap when their fade
// starts. A GO during a fade starts the next fade from wherever the running one has got to.
PlaybackState evaluate_playback(const CueList& list, std::span<const PlaybackEvent> events,
                                std::span<const FixtureState> base, double t);

// The fixtures as `state` leaves them when playback is all there is: `base` (the show's look) with
// every parameter playback holds on top.
std::vector<FixtureState> apply_playback(const PlaybackState& state, std::span<const FixtureState> base);

// The events of an interactive session (window, network coils): a log evaluated at any time.
class Playback {
public:
    Playback() = default;
    // A log laid out beforehand (a replay's timeline, a still's moment), in time order.
    explicit Playback(std::vector<PlaybackEvent> events) : events_(std::move(events)) {}

    void go(double t) { events_.push_back({t, PlaybackAction::go, {}}); }
    void back(double t) { events_.push_back({t, PlaybackAction::back, {}}); }
    void go_to(CueNumber cue, double t) { events_.push_back({t, PlaybackAction::go_to, cue}); }
    void jump_to(CueNumber cue, double t) { events_.push_back({t, PlaybackAction::jump_to, cue}); }
    void release(double t) { events_.push_back({t, PlaybackAction::release, {}}); }

    PlaybackState state(const CueList& list, std::span<const FixtureState> base, double t) const {
        return evaluate_playback(list, events_, base, t);
    }

private:
    std::vector<PlaybackEvent> events_;
};

}  // namespace previs
