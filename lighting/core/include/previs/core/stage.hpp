// The stage state: what every fixture does now, merged from its sources (cue playback, the
// network, the UI programmer) per fixture and parameter. The latest change takes precedence; the
// programmer sits on top of both; the show's own look is underneath everything. A pure model on an
// injected clock (as OLA's DmxSource merging), so tests jump the clock instead of sleeping.
#pragma once

#include <array>
#include <chrono>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"

namespace previs {

enum class Source : std::uint8_t { playback, network, programmer };
inline constexpr std::size_t kSourceCount = 3;
std::string_view source_name(Source s);

// What the network's values do once it has been silent for longer than the timeout: stay on
// stage (a console that crashed leaves the look up) or give way to the sources underneath.
enum class Silence : std::uint8_t { hold, release };

struct StageSettings {
    std::chrono::duration<double> network_timeout{3.0};
    Silence on_silence = Silence::hold;
};

class Stage {
public:
    using Clock = std::chrono::steady_clock;
    using Time = Clock::time_point;

    // `base` is the show's look, one state per rig fixture.
    explicit Stage(std::vector<FixtureState> base, StageSettings settings = {});

    // `source` sets `params` of `fixture` to their values in `values` at `now`. Only a parameter
    // whose value changes (or that the source did not hold, or held before falling silent) takes
    // the time `now`, so a console refreshing unchanged values at 44 Hz does not take back what a
    // later change by another source took. Every call is a sign of life from the source.
    void set(Source source, std::size_t fixture, ParamSet params, const FixtureState& values, Time now);
    // `source` holds exactly `params[f]` of each fixture f at `values[f]`, letting go of the rest
    // (cue playback's output each frame).
    void hold(Source source, std::span<const ParamSet> params, std::span<const FixtureState> values, Time now);
    // `source` lets go of `params` of `fixture` (a programmer clear, a release).
    void release(Source source, std::size_t fixture, ParamSet params = kAllParams);
    void release(Source source);

    // The rig changed: `base` is the new show's look, and previous[i] the index fixture i had
    // before (nullopt: a new fixture, which no source holds yet). Each surviving fixture keeps
    // what every source holds of it, with its times; a fixture left out of `previous` is gone.
    void remap(std::vector<FixtureState> base, std::span<const std::optional<std::size_t>> previous);

    // The merged state of one fixture, or of all.
    FixtureState resolve(std::size_t fixture, Time now) const;
    std::vector<FixtureState> resolve(Time now) const;
    // The source whose value `fixture` shows for `param`; nullopt = the show's own look.
    std::optional<Source> controller(std::size_t fixture, Param param, Time now) const;
    // What `source` holds of `fixture`, whether or not it shows.
    ParamSet held(Source source, std::size_t fixture) const;
    // Whether the network's values of `fixture` are older than the timeout.
    bool silent(std::size_t fixture, Time now) const;

    std::size_t size() const { return base_.size(); }
    const FixtureState& base(std::size_t fixture) const { return base_[fixture]; }
    std::span<const FixtureState> base() const { return base_; }
    const StageSettings& settings() const { return settings_; }

private:
    struct Held {
        FixtureState values;
        ParamSet params;
        std::array<Time, kParamCount> changed{};
        Time heard{};
    };
    const Held& held_of(Source s, std::size_t fixture) const { return layers_[static_cast<std::size_t>(s)][fixture]; }
    bool silent(const Held& h, Source s, Time now) const;

    std::vector<FixtureState> base_;
    StageSettings settings_;
    std::array<std::vector<Held>, kSourceCount> layers_;
};

}  // namespace previs
