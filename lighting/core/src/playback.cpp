// Cue playback as a pure function of the cue list, the event log, the show's look and the time.
//
// Semantics
// ---------
// Cue numbers. CueNumber::parse takes digits with an optional point and one to three decimals:
//   "1", "1.5", "12.125", "0.5". No sign, no exponent, no spaces, no bare "1." or ".5". text()
//   prints without trailing zeros ("2.100" reads as 2.1 and prints "2.1").
// Looks. cue_look(list, k, base) is what cue k asks for, per fixture and param:
//   tracking: the value from the latest cue <= k that records the param. A param no cue <= k
//     records is not held: its params bit is clear and its value is base's.
//   cue_only: cue k's own values only.
//   move_in_black: if fixture f is dark at the end of cue k (its Dimmer in k's look is 0, held or
//     from base) and lit in cue k+1 (Dimmer > 0 in k+1's look), k's look also holds k+1's values
//     of f's position, colour and beam params (those k+1's look holds); Look::moved_in_black marks
//     them. Playback times such a param with delay = cue k's intensity delay + fade and fade = cue
//     k's fade for the param's group, so the head moves only once it is dark.
// Events (in time order; those after t are ignored; equal times apply in log order):
//   go: the next cue after the current one; from nothing, the first cue; past the last, nothing.
//   back: the previous cue, every param fading in list.back_fade_s with no delay; from the first
//     cue or from nothing, nothing.
//   go_to n: cue n with its own times (forwards or backwards); an unknown number is ignored.
//   jump_to n: go_to n with every fade and delay 0 (move-in-black moves too), otherwise alike
//     (follows included): the record of a cue puts its look on stage at once.
//   release: playback lets go of everything at once: no param held, current = nullopt, nothing
//     running. A go afterwards starts again from the first cue.
//   An event that does nothing (go past the last cue, back from the first, go_to an unknown
//   number) is ignored entirely: it does not cancel a pending follow either.
// Transitions. A go, back or go_to to cue k at time tg starts a transition to k's look. For each
//   fixture and param:
//   - held by k's look and by the previous transition's target with the same value: unchanged;
//     the output passes through from the previous transition, so a fade still running there goes
//     on running (several cues fade at once);
//   - held by k's look with another value, or newly held: value(t) = blend(out_prev(t), target, p),
//     p = clamp((t - tg - delay) / fade, 0, 1) with the Timing of the param's group in cue k
//     (cue.timing_of(param_group(param))), back_fade_s and no delay for a back, or the
//     move-in-black timing above; fade 0 jumps at tg + delay. out_prev(t) is what the previous
//     transition outputs at t (still moving if it is still fading); a newly held param fades from
//     the base value;
//   - not held by k's look any more (cue-only, release): not held at once, value = base.
//   Continuous params interpolate linearly: Pan, Tilt, Zoom, Dimmer, Focus1, Iris, Frost1, Haze1,
//   Fan1, Color's rgb (linear), the rotation and spin of Gobo1Pos, Gobo2Pos and Prism1Pos. Discrete parts snap to
//   the target when the param's fade starts (t >= tg + delay): gobo slot and shake, prism slot,
//   colour wheel slot (Color's rgb still interpolates), Shutter1's mode and strobe_hz.
// Follow. A cue with follow_s gone to at tg by go or go_to (a follow's go included) makes an
//   automatic go at tg + max(follow_s, 0), unless an event that does something comes first or at
//   the same time. Chains work (1 follows to 2 follows to 3). A follow on the last cue does nothing;
//   a back does not follow (it would undo the back). follow_at_s reports the pending follow (> t).
// State at t. current: the cue last gone to (by go, back, go_to or follow). running: the cues whose
//   transitions are still in progress at t (tg <= t < tg + duration), oldest first, with progress
//   (t - tg) / duration; duration = cue.duration_s() (the longest delay + fade of its four groups),
//   extended to the end of its move-in-black moves if it has any, or back_fade_s for a back.
//   A release ends every transition before it.
// Effects. Each transition to cue k at tg sets the effects on stage to cue_effects(list, k): one
//   already running from the same cue with the same number runs on with its start time (a
//   tracking list carries it through the cues after); one newly wanted starts at tg; one no longer
//   wanted stops at tg and fades out in its fade_out_s. A release ends every effect at once
//   (those fading out too), without a fade. state.effects lists those running or fading out at t (effect.hpp evaluates them).
// Purity and cost. The result depends only on the arguments. The output of a transition equals
//   its target once its own fades are complete and the transition before it had settled, so
//   evaluation starts from the latest transition settled by t and steps through the few after it.
#include "previs/core/playback.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <limits>

namespace previs {

namespace {

constexpr std::size_t kGroups = 4;

struct Transition {
    double start_s = 0.0;
    std::optional<std::size_t> cue;  // nullopt: a release
    bool back = false;
    bool jump = false;  // every fade and delay 0
    // From when its output is its target, at the latest (an upper bound: see history()).
    double settled_s = 0.0;
};

struct History {
    std::vector<Transition> transitions;
    std::optional<std::size_t> current;
    std::optional<double> follow_at_s;
};

bool is_intensity(std::size_t group) { return static_cast<ParamGroup>(group) == ParamGroup::intensity; }

// The move-in-black timing of group `g` in `cue`: after the intensity fade, in the group's fade.
Timing moved_timing(const Cue& cue, std::size_t g) {
    return {cue.timing_of(static_cast<ParamGroup>(g)).fade_s, cue.timing_of(ParamGroup::intensity).end_s()};
}

// How long a go to `cue` may run at most, without looking at the cue's look: move-in-black may
// move any non-intensity group after the intensity fade.
double duration_bound(const CueList& list, const Cue& cue) {
    double d = cue.duration_s();
    if (list.move_in_black)
        for (std::size_t g = 0; g < kGroups; ++g)
            if (!is_intensity(g)) d = std::max(d, moved_timing(cue, g).end_s());
    return d;
}

// The transitions the events (and the follows they lead to) make up to t. Cheap: no look is
// computed, so it may run over the whole log every call.
History history(const CueList& list, std::span<const PlaybackEvent> events, double t) {
    History h;
    std::optional<double> follow;
    double settled = -std::numeric_limits<double>::infinity();

    const auto start = [&](double at, std::optional<std::size_t> cue, bool back, bool jump = false) {
        if (!cue) {
            settled = at;  // a release holds nothing, whatever ran before it
        } else {
            // Params passed through come from the transition before, so this one has settled
            // only once that one has too.
            const double d = jump ? 0.0 : back ? list.back_fade_s : duration_bound(list, list.cues[*cue]);
            settled = std::max(settled, at + d);
        }
        h.transitions.push_back({at, cue, back, jump, settled});
        h.current = cue;
        follow.reset();
        if (cue && !back && *cue + 1 < list.cues.size()) {
            if (const auto& f = list.cues[*cue].follow_s) follow = at + std::max(*f, 0.0);
        }
    };
    const auto go = [&](double at) {
        const std::size_t next = h.current ? *h.current + 1 : 0;
        if (next < list.cues.size()) start(at, next, false);
    };
    const auto fire_follows = [&](auto due) {
        while (follow && due(*follow)) {
            const double at = *follow;
            follow.reset();
            go(at);
        }
    };

    [[maybe_unused]] double previous = -std::numeric_limits<double>::infinity();
    for (const PlaybackEvent& e : events) {
        assert(e.time_s >= previous && "playback events are in time order");
        previous = e.time_s;
        if (e.time_s > t) break;
        // An event at the very time of a follow takes its place.
        fire_follows([&](double at) { return at < e.time_s; });
        switch (e.action) {
            case PlaybackAction::go: go(e.time_s); break;
            case PlaybackAction::back:
                if (h.current && *h.current > 0) start(e.time_s, *h.current - 1, true);
                break;
            case PlaybackAction::go_to:
            case PlaybackAction::jump_to:
                if (const auto k = list.find(e.cue)) start(e.time_s, *k, false, e.action == PlaybackAction::jump_to);
                break;
            case PlaybackAction::release: start(e.time_s, std::nullopt, false); break;
        }
    }
    fire_follows([&](double at) { return at <= t; });
    h.follow_at_s = follow;
    return h;
}

// Where one group of one transition has got to at t.
struct Step {
    float p = 0.0f;
    bool started = false;  // t >= start + delay: discrete parts have snapped
};

Step step_at(Timing timing, double start_s, double t) {
    const double begin = start_s + timing.delay_s;
    if (t < begin) return {};
    // Complete by the very expression settled_s is made of, whatever the rounding of the division.
    if (timing.fade_s <= 0.0 || t >= start_s + timing.end_s()) return {1.0f, true};
    return {static_cast<float>(std::min(1.0, (t - begin) / timing.fade_s)), true};
}

void blend(Param param, const FixtureState& to, Step s, FixtureState& out) {
    if (s.started) blend_param(param, to, s.p, out);
}

template <typename F>
void for_each_param(ParamSet set, F&& f) {
    for (unsigned long bits = set.to_ulong(); bits != 0; bits &= bits - 1)
        f(static_cast<Param>(std::countr_zero(bits)));
}

// A transition of the evaluated window, with everything that does not depend on the fixture.
struct Stepper {
    const Transition* transition = nullptr;
    std::optional<std::size_t> slot;                   // its cue's entry among the window's looks; nullopt: a release
    std::array<std::array<Step, 2>, kGroups> steps{};  // [group][moved in black]
};

// The effects on stage at t after `transitions` (all those up to t).
std::vector<RunningEffect> effects_at(const CueList& list, const std::vector<Transition>& transitions, double t) {
    std::vector<RunningEffect> on;
    for (const Transition& tr : transitions) {
        if (!tr.cue) {  // a release lets go of every effect at once, those fading out too
            on.clear();
            continue;
        }
        std::erase_if(on, [&](const RunningEffect& r) { return effect_ended(r, tr.start_s); });
        const std::vector<CueEffectRef> wanted = cue_effects(list, *tr.cue);
        const auto is_wanted = [&](const RunningEffect& r) {
            return std::ranges::any_of(wanted, [&](const CueEffectRef& w) {
                return r.cue == w.cue && list.cues[w.cue].effects[w.effect].number == r.effect.number;
            });
        };
        for (RunningEffect& r : on) {
            if (!r.stop_s && !is_wanted(r)) r.stop_s = tr.start_s;
        }
        for (const CueEffectRef& w : wanted) {
            const Effect& e = list.cues[w.cue].effects[w.effect];
            const bool running = std::ranges::any_of(on, [&](const RunningEffect& r) {
                return !r.stop_s && r.cue == w.cue && r.effect.number == e.number;
            });
            if (!running) on.push_back({e, tr.start_s, std::nullopt, w.cue});
        }
    }
    std::erase_if(on, [&](const RunningEffect& r) { return effect_ended(r, t); });
    return on;
}

}  // namespace

PlaybackState evaluate_playback(const CueList& list, std::span<const PlaybackEvent> events,
                                std::span<const FixtureState> base, double t) {
    const History h = history(list, events, t);
    const std::vector<Transition>& all = h.transitions;

    // The latest transition whose output at t is exactly its target: nothing before it matters.
    std::optional<std::size_t> settled;
    for (std::size_t i = all.size(); i-- > 0;) {
        if (all[i].settled_s <= t) {
            settled = i;
            break;
        }
    }
    const std::size_t first = settled.value_or(0);

    // The cues the window goes to, each once: their looks are built a fixture at a time below.
    std::vector<std::size_t> cues;
    for (std::size_t i = first; i < all.size(); ++i)
        if (all[i].cue) cues.push_back(*all[i].cue);
    std::ranges::sort(cues);
    const auto [last, end] = std::ranges::unique(cues);
    cues.erase(last, end);

    std::vector<Stepper> window;
    window.reserve(all.size() - first);
    for (std::size_t i = first; i < all.size(); ++i) {
        const Transition& tr = all[i];
        Stepper s{&tr, std::nullopt, {}};
        if (tr.cue) {
            s.slot = static_cast<std::size_t>(std::ranges::lower_bound(cues, *tr.cue) - cues.begin());
            const Cue& cue = list.cues[*tr.cue];
            for (std::size_t g = 0; g < kGroups; ++g) {
                const Timing own = tr.jump   ? Timing{0.0, 0.0}
                                   : tr.back ? Timing{list.back_fade_s, 0.0}
                                             : cue.timing_of(static_cast<ParamGroup>(g));
                const Timing moved = tr.jump || tr.back || is_intensity(g) ? own : moved_timing(cue, g);
                s.steps[g] = {step_at(own, tr.start_s, t), step_at(moved, tr.start_s, t)};
            }
        }
        window.push_back(s);
    }

    PlaybackState state;
    state.current = h.current;
    state.follow_at_s = h.follow_at_s;
    state.effects = effects_at(list, all, t);
    state.params.assign(base.size(), {});
    state.values.assign(base.begin(), base.end());

    // The settled transition's output is its target; the later ones step from there. A fixture at
    // a time, so that its looks and states stay in cache.
    const std::size_t stepped = settled ? 1 : 0;
    std::vector<FixtureLook> looks(cues.size());
    std::vector<ParamSet> moved_anywhere(cues.size());  // per cue: for the running cues' durations
    for (std::size_t f = 0; f < base.size(); ++f) {
        fixture_looks(list, cues, f, base[f], looks);
        if (list.move_in_black)
            for (std::size_t j = 0; j < cues.size(); ++j) moved_anywhere[j] |= looks[j].moved_in_black;

        FixtureState out = base[f];
        const FixtureLook* prev = nullptr;
        if (settled && window.front().slot) {
            prev = &looks[*window.front().slot];
            out = prev->values;
        }
        for (std::size_t w = stepped; w < window.size(); ++w) {
            if (!window[w].slot) {
                out = base[f];
                prev = nullptr;
                continue;
            }
            const FixtureLook& target = looks[*window[w].slot];
            const ParamSet held_before = prev ? prev->params : ParamSet{};
            for_each_param(held_before & ~target.params, [&](Param p) { copy_param(p, base[f], out); });
            ParamSet changed = target.params;
            for_each_param(target.params & held_before, [&](Param p) {
                if (same_param(p, target.values, prev->values)) changed.reset(static_cast<std::size_t>(p));
            });
            for_each_param(changed, [&](Param p) {
                const auto g = static_cast<std::size_t>(param_group(p));
                const bool moved = target.moved_in_black.test(static_cast<std::size_t>(p));
                blend(p, target.values, window[w].steps[g][moved], out);
            });
            prev = &target;
        }
        state.values[f] = out;
        if (prev) state.params[f] = prev->params;
    }

    // Transitions up to the settled one are complete (settled_s bounds their ends); a release ends
    // those before it, and none comes after the settled one since a release settles at once.
    for (std::size_t w = stepped; w < window.size(); ++w) {
        const Transition& tr = *window[w].transition;
        if (!tr.cue) continue;
        if (tr.jump) continue;  // complete as it starts
        double duration = list.back_fade_s;
        if (!tr.back) {
            const Cue& cue = list.cues[*tr.cue];
            duration = cue.duration_s();
            for_each_param(moved_anywhere[*window[w].slot], [&](Param p) {
                duration = std::max(duration, moved_timing(cue, static_cast<std::size_t>(param_group(p))).end_s());
            });
        }
        if (t < tr.start_s + duration) state.running.push_back({*tr.cue, (t - tr.start_s) / duration});
    }
    return state;
}

std::vector<FixtureState> apply_playback(const PlaybackState& state, std::span<const FixtureState> base) {
    assert(state.params.size() == base.size() && state.values.size() == base.size());
    std::vector<FixtureState> states(base.begin(), base.end());
    for (std::size_t f = 0; f < states.size(); ++f)
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (state.params[f].test(p)) copy_param(static_cast<Param>(p), state.values[f], states[f]);
    return states;
}

}  // namespace previs
