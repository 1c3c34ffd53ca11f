// One frame of the stage, the same for the window, `previs serve`, the replays, the stills and the
// benches: the presses drive cue playback, the cues' effects run on playback's values, playback and
// the network's universes are merged on the stage with the programmer on top, the programmer's
// effects run on what the stage resolves, the heads move towards what the stage resolves at their
// types' speeds, and the frame's spots come out with the strobes averaged over one exposure.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/effect.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/rig_motion.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"
#include "previs/core/timeline.hpp"

namespace previs {

// The exposure every frame's strobes are averaged over, everywhere a frame is drawn. 1/30 s: the
// window and the replays show about 30 frames a second (replay's default --fps), and a camera
// filming a show at 30 fps integrates a strobe's flashes over the same 1/30 s, so a still, a
// snapshot of `serve` and a frame of the window show one strobe alike. `serve` runs at the DMX
// refresh of 44 Hz, but what it shows is a picture of the look, not a DMX frame: it uses this too.
inline constexpr double kFrameExposure_s = 1.0 / 30.0;

// What a playback key does, wherever it was pressed: the window's keys and buttons, a command
// line, a network's coils (control::playback_press).
enum class PlaybackPress : std::uint8_t { go, back, release };
void press(Playback& playback, PlaybackPress what, double t);

struct FrameInput {
    std::span<const PlaybackPress> presses{};  // at time_s, in order
    std::span<const Universe> universes{};     // the network's snapshot; empty without a network
    double time_s = 0.0;                       // the show clock: playback, gobo spin and shake, strobe
    Stage::Time now{};                         // the stage's clock: latest change wins, network silence
    bool instant = false;                      // heads jump to their targets instead of moving
};

struct Frame {
    PlaybackState playback;             // for the cue list's display and record
    std::vector<FixtureState> targets;  // what the stage resolves, one per rig fixture
    std::vector<FixtureState> states;   // the targets with pan and tilt where the heads are
    std::vector<Spot> spots;            // what the renderer draws
    Atmosphere atmosphere;              // the air it draws them in: the show's and the hazers'
};

class FrameStep {
public:
    // Every head starts at the show's look.
    explicit FrameStep(const Show& show, StageSettings settings = {}, Playback playback = {});

    // The frame at in.time_s of `show` (the one this step was made or last rig_changed for)
    // playing `cues`. Heads move for the show-clock time since the previous step (none on the
    // first), so a slow frame moves them further, as real time goes.
    Frame step(const Show& show, const CueList& cues, const FrameInput& in);

    // The moment t of `events` on `cues` with nothing else on stage and every head where playback
    // puts it: a pure function of t (what stills and render draw: a cue's end state). With
    // `effect_phase` every running effect is at that phase (0..1 of a period since it started,
    // fades complete: EffectClock) rather than at t.
    static Frame at(const Show& show, const CueList& cues, std::span<const PlaybackEvent> events, double t,
                    std::optional<double> effect_phase = std::nullopt);

    // The step a replay of `timeline` makes its frames with: playing its events, the stage and
    // every head settled in its starts_after cue's end state (the show's look from the top), the
    // show clock at its clock_s.
    static FrameStep replaying(const Show& show, const CueList& cues, const Timeline& timeline);
    // The moment t of `timeline` as a replay at `fps` shows it: the heads moving at their speeds,
    // stepped at every frame k / fps from t = 0 up to t, exactly as a replay steps its frames
    // (replay_time), so that the image at t = k / fps is frame k. A pure function of t and fps.
    static Frame replayed(const Show& show, const CueList& cues, const Timeline& timeline, double t, double fps);

    // A frame that is not drawn, as step moves playback and the heads: what a replay's frames
    // before its first (a shard's, --frames A-B) and those already written (--resume) cost.
    void advance(const Show& show, const CueList& cues, const FrameInput& in) { move_heads(show, cues, in); }

    // The rig changed to show.rig: previous[i] is the index rig fixture i had before (nullopt: a
    // new fixture, at the show's look). Surviving fixtures keep what every source holds of them,
    // the programmer included, and their heads stay where they are.
    void rig_changed(const Show& show, std::span<const std::optional<std::size_t>> previous);

    // The UI's way to the programmer (Stage::set with Source::programmer), and to playback.
    Stage& stage() { return stage_; }
    const Stage& stage() const { return stage_; }
    Playback& playback() { return playback_; }
    const Playback& playback() const { return playback_; }

    // The programmer's effects, run on top of everything at the show clock (FrameInput::time_s).
    // Starting one whose number runs already replaces it; stopping fades it out from t.
    void start_effect(Effect effect, double t);
    bool stop_effect(int number, double t);  // whether one of that number was running
    void stop_effects(double t);
    // Those running (stopped ones fading out included) at the last step.
    const std::vector<RunningEffect>& programmer_effects() const { return effects_; }
    // Those not stopped, without their start: what record copies into a cue.
    std::vector<Effect> recordable_effects() const;
    void clear_effects() { effects_.clear(); }
    // Position preset `number` is gone: the effects around it go round their own centre.
    void unlink_preset(int number) {
        for (RunningEffect& r : effects_)
            if (r.effect.around_preset == number) r.effect.around_preset.reset();
    }

private:
    // A step without the spots and the air: the frame's playback, targets and head states.
    Frame move_heads(const Show& show, const CueList& cues, const FrameInput& in);

    Stage stage_;
    Playback playback_;
    RigMotion motion_;
    std::optional<double> last_s_;        // the previous step's time_s
    double clock_offset_s_ = 0.0;         // the show clock at time_s 0 (a replay's Timeline::clock_s)
    std::optional<double> effect_phase_;  // at(): effects at a phase instead of at time_s
    std::vector<RunningEffect> effects_;  // the programmer's
};

// The time of a replay's frame k at `fps`: k / fps, computed one way everywhere (not accumulated,
// so frame k is exact and FrameStep::replayed steps through the same times).
inline double replay_time(long long k, double fps) { return double(k) / fps; }

// One cue's still (`previs stills`, `bench --stills`): the frame of its end state (still_moment):
// its playback state (for the review page), the spots to draw and the air they cross. The cue's
// effects are at `effect_phase` (0..1 of a period; 0, the default: the moment each started).
struct StillState {
    std::vector<FixtureState> states;
    std::vector<ParamSet> held;
    std::vector<Spot> spots;
    Atmosphere atmosphere;
};
inline constexpr double kStillEffectPhase = 0.0;
StillState still_state(const Show& show, const CueList& list, std::size_t cue, double effect_phase = kStillEffectPhase);

}  // namespace previs
