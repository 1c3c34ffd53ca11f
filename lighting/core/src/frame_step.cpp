#include "previs/core/frame_step.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/network_source.hpp"

namespace previs {

void press(Playback& playback, PlaybackPress what, double t) {
    switch (what) {
        case PlaybackPress::go: playback.go(t); break;
        case PlaybackPress::back: playback.back(t); break;
        case PlaybackPress::release: playback.release(t); break;
    }
}

FrameStep::FrameStep(const Show& show, StageSettings settings, Playback playback)
    : stage_(show.fixture_states, settings), playback_(std::move(playback)), motion_(show.fixture_states) {}

Frame FrameStep::step(const Show& show, const CueList& cues, const FrameInput& in) {
    Frame frame = move_heads(show, cues, in);
    frame.spots = frame_spots(show, frame.states, clock_offset_s_ + in.time_s, kFrameExposure_s);
    frame.atmosphere = frame_atmosphere(show, frame.states);
    return frame;
}

Frame FrameStep::move_heads(const Show& show, const CueList& cues, const FrameInput& in) {
    assert(stage_.size() == show.rig.fixtures.size());
    for (const PlaybackPress p : in.presses) press(playback_, p, in.time_s);
    Frame frame;
    frame.playback = playback_.state(cues, show.fixture_states, in.time_s);
    const EffectClock clock{in.time_s, effect_phase_};
    // The cues' effects are part of what playback gives: the network and the programmer may take
    // their parameters over as they take over cue values.
    apply_effects(show.rig, frame.playback.effects, clock, frame.playback.values, frame.playback.params, &show.presets);
    stage_.hold(Source::playback, frame.playback.params, frame.playback.values, in.now);
    follow_network(show.rig, in.universes, stage_);
    frame.targets = stage_.resolve(in.now);
    std::erase_if(effects_, [&](const RunningEffect& r) { return effect_ended(r, in.time_s); });
    apply_effects(show.rig, effects_, clock, frame.targets, {}, &show.presets);
    const double dt = last_s_ ? std::max(0.0, in.time_s - *last_s_) : 0.0;
    last_s_ = in.time_s;
    motion_.step(show.rig, frame.targets, static_cast<float>(dt), in.instant);
    frame.states = motion_.states(frame.targets);
    return frame;
}

Frame FrameStep::at(const Show& show, const CueList& cues, std::span<const PlaybackEvent> events, double t,
                    std::optional<double> effect_phase) {
    FrameStep still(show, {}, Playback({events.begin(), events.end()}));
    still.effect_phase_ = effect_phase;
    return still.step(show, cues, {.time_s = t, .instant = true});
}

FrameStep FrameStep::replaying(const Show& show, const CueList& cues, const Timeline& timeline) {
    FrameStep replay(show, {}, Playback(timeline.events));
    replay.clock_offset_s_ = timeline.clock_s;
    if (timeline.starts_after) {
        const PlaybackEvent jump{0.0, PlaybackAction::jump_to, *timeline.starts_after};
        replay.motion_ = RigMotion(at(show, cues, {&jump, 1}, 0.0).targets);
    }
    return replay;
}

Frame FrameStep::replayed(const Show& show, const CueList& cues, const Timeline& timeline, double t, double fps) {
    assert(fps > 0.0 && t >= 0.0);
    FrameStep replay = replaying(show, cues, timeline);
    // The frames before t only move the heads; their spots are not wanted.
    for (long long k = 0; replay_time(k, fps) < t; ++k) replay.advance(show, cues, {.time_s = replay_time(k, fps)});
    return replay.step(show, cues, {.time_s = t});
}

void FrameStep::rig_changed(const Show& show, std::span<const std::optional<std::size_t>> previous) {
    assert(previous.size() == show.rig.fixtures.size());
    stage_.remap(show.fixture_states, previous);
    motion_.remap(previous, show.fixture_states);
    for (RunningEffect& r : effects_) remap_effect_members(r.effect, previous);
}

void FrameStep::start_effect(Effect effect, double t) {
    std::erase_if(effects_, [&](const RunningEffect& r) { return r.effect.number == effect.number; });
    effects_.push_back({std::move(effect), t, std::nullopt, std::nullopt});
}

bool FrameStep::stop_effect(int number, double t) {
    bool stopped = false;
    for (RunningEffect& r : effects_) {
        if (r.effect.number != number || r.stop_s) continue;
        r.stop_s = t;
        stopped = true;
    }
    return stopped;
}

void FrameStep::stop_effects(double t) {
    for (RunningEffect& r : effects_)
        if (!r.stop_s) r.stop_s = t;
}

std::vector<Effect> FrameStep::recordable_effects() const {
    std::vector<Effect> running;
    for (const RunningEffect& r : effects_)
        if (!r.stop_s) running.push_back(r.effect);
    return running;
}

StillState still_state(const Show& show, const CueList& list, std::size_t cue, double effect_phase) {
    const StillMoment moment = still_moment(list, cue);
    Frame frame = FrameStep::at(show, moment.list, moment.events, moment.time_s, effect_phase);
    return {std::move(frame.states), std::move(frame.playback.params), std::move(frame.spots), frame.atmosphere};
}

}  // namespace previs
