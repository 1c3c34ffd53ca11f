// What effects cost the frame step (the one every window frame, replay frame and still goes
// through): 1,000 fixtures, each running three effects of one cue (a circle on pan and tilt, a
// sine on the dimmer, a square on the zoom, all spread 360 over the rig), beside the same frame
// step with the cue's values and no effects. The circle in degrees, or in metres on stage (each
// fixture aimed with aim_at every frame).
#include <benchmark/benchmark.h>

#include <vector>

#include "previs/core/frame_step.hpp"

namespace previs {
namespace {

constexpr int kFixtures = 1000;

Show rig_of_heads() {
    Show show;
    FixtureType type;
    type.name = "Head";
    show.rig.types.push_back(type);
    for (int i = 0; i < kFixtures; ++i) {
        Fixture f;
        f.number = 1001 + i;
        f.name = "Head";
        f.position = {float(i % 50) * 0.4f - 10.0f, float(i / 50) * 0.5f - 5.0f, 8.0f};
        show.rig.fixtures.push_back(f);
    }
    FixtureState base;
    base.dimmer = 0.5f;
    show.fixture_states.assign(kFixtures, base);
    return show;
}

enum class With { nothing, effects, metres };

CueList one_cue(With with) {
    Cue cue;
    cue.number = CueNumber::whole(1);
    cue.timing = {0.0, 0.0};
    FixtureState v;
    v.dimmer = 0.8f;
    v.tilt_deg = 30.0f;
    for (std::size_t f = 0; f < kFixtures; ++f)
        cue.fixtures.push_back({f, param_bit(Param::Dimmer) | param_bit(Param::Tilt), v});
    if (with != With::nothing) {
        std::vector<CellRef> all;
        for (std::size_t f = 0; f < kFixtures; ++f) all.push_back({f, std::nullopt});
        Effect circle;
        circle.number = 1;
        circle.shape = Shape::circle;
        circle.size = with == With::metres ? 1.0f : 20.0f;
        circle.space = with == With::metres ? ShapeSpace::metres : ShapeSpace::degrees;
        circle.rate_hz = 0.5;
        circle.spread_deg = 360.0;
        circle.members = all;
        Effect sine = circle;
        sine.number = 2;
        sine.shape = Shape::none;
        sine.space = ShapeSpace::degrees;
        sine.param = Param::Dimmer;
        sine.size = 0.2f;
        Effect square = sine;
        square.number = 3;
        square.param = Param::Zoom;
        square.waveform = Waveform::square;
        square.size = 5.0f;
        cue.effects = {circle, sine, square};
    }
    CueList list;
    list.cues.push_back(std::move(cue));
    return list;
}

void frame_step(benchmark::State& state, With with) {
    const Show show = rig_of_heads();
    const CueList list = one_cue(with);
    FrameStep step(show, {}, Playback({{0.0, PlaybackAction::go, {}}}));
    double t = 0.0;
    for (auto _ : state) {
        t += 1.0 / 60.0;
        Frame frame = step.step(show, list, {.time_s = t});
        benchmark::DoNotOptimize(frame.spots.data());
        benchmark::ClobberMemory();
    }
    state.counters["fixtures"] = kFixtures;
}

BENCHMARK_CAPTURE(frame_step, no_effects, With::nothing)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame_step, three_effects_each, With::effects)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(frame_step, three_effects_each_metres, With::metres)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace previs
