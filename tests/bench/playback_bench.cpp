// What one playback evaluation costs at show scale: 512 fixtures, 12 tracking cues each recording
// Pan, Tilt, Dimmer, Color and Gobo1 of every fixture with 10 s fades, evaluated once a frame.
#include <benchmark/benchmark.h>

#include <vector>

#include "previs/core/playback.hpp"

namespace previs {
namespace {

constexpr std::size_t kFixtures = 512;
constexpr int kCues = 12;
constexpr int kGos = 10;

CueList show_list() {
    CueList list;
    const ParamSet recorded = param_bit(Param::Pan) | param_bit(Param::Tilt) | param_bit(Param::Dimmer) |
                              param_bit(Param::Color) | param_bit(Param::Gobo1);
    for (int k = 0; k < kCues; ++k) {
        Cue cue;
        cue.number = CueNumber::whole(k + 1);
        cue.timing = {10.0, 0.0};
        for (std::size_t f = 0; f < kFixtures; ++f) {
            CueFixture cf;
            cf.fixture = f;
            cf.params = recorded;
            const float x = static_cast<float>(k) + 0.001f * static_cast<float>(f);
            cf.values.pan_deg = 30.0f * x;
            cf.values.tilt_deg = 10.0f * x;
            cf.values.dimmer = static_cast<float>((k + 1) % 4) * 0.25f + 0.1f;
            cf.values.color = {1.0f, 0.1f * static_cast<float>(k % 10), 0.5f};
            cf.values.color_slot = k % 3;
            cf.values.gobos[0].slot = k % 5;
            cue.fixtures.push_back(cf);
        }
        list.cues.push_back(std::move(cue));
    }
    return list;
}

// 10 GOs; `fading` of them (the latest) still fading at the evaluated time.
void evaluate(benchmark::State& state) {
    const int fading = static_cast<int>(state.range(0));
    const CueList list = show_list();
    const std::vector<FixtureState> base(kFixtures);
    std::vector<PlaybackEvent> events;
    // The first GOs are far enough apart to complete; the last `fading` ones come 0.5 s apart.
    double t = 0.0;
    for (int i = 0; i < kGos; ++i) {
        events.push_back({t, PlaybackAction::go, {}});
        t += i < kGos - fading ? 20.0 : 0.5;
    }
    const double at = events.back().time_s + 0.5;
    const PlaybackState check = evaluate_playback(list, events, base, at);
    if (static_cast<int>(check.running.size()) != fading) state.SkipWithError("wrong number of fading cues");
    for (auto _ : state) {
        PlaybackState s = evaluate_playback(list, events, base, at);
        benchmark::DoNotOptimize(s.values.data());
        benchmark::ClobberMemory();
    }
    state.counters["fixtures"] = kFixtures;
}

BENCHMARK(evaluate)->ArgName("fading")->Arg(10)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace previs
