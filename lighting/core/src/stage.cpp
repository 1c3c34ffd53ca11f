#include "previs/core/stage.hpp"

#include <cassert>

namespace previs {

std::string_view source_name(Source s) {
    switch (s) {
        case Source::playback: return "playback";
        case Source::network: return "network";
        case Source::programmer: return "programmer";
    }
    return "?";
}

Stage::Stage(std::vector<FixtureState> base, StageSettings settings) : base_(std::move(base)), settings_(settings) {
    for (auto& layer : layers_) layer.resize(base_.size());
}

// Only the network can fall silent: playback and the programmer live in this process and hold
// their values until they change or let go.
bool Stage::silent(const Held& h, Source s, Time now) const {
    return s == Source::network && now - h.heard > settings_.network_timeout;
}

bool Stage::silent(std::size_t fixture, Time now) const {
    const Held& h = held_of(Source::network, fixture);
    return h.params.any() && silent(h, Source::network, now);
}

void Stage::set(Source source, std::size_t fixture, ParamSet params, const FixtureState& values, Time now) {
    assert(fixture < size());
    Held& h = layers_[static_cast<std::size_t>(source)][fixture];
    const bool returning = silent(h, source, now);
    for (std::size_t i = 0; i < kParamCount; ++i) {
        if (!params.test(i)) continue;
        const Param p = static_cast<Param>(i);
        if (!h.params.test(i) || returning || !same_param(p, h.values, values)) h.changed[i] = now;
        copy_param(p, values, h.values);
    }
    h.params |= params;
    if (now > h.heard) h.heard = now;
}

void Stage::hold(Source source, std::span<const ParamSet> params, std::span<const FixtureState> values, Time now) {
    assert(params.size() == size() && values.size() == size());
    for (std::size_t f = 0; f < size(); ++f) {
        release(source, f, ~params[f]);
        set(source, f, params[f], values[f], now);
    }
}

void Stage::release(Source source, std::size_t fixture, ParamSet params) {
    assert(fixture < size());
    layers_[static_cast<std::size_t>(source)][fixture].params &= ~params;
}

void Stage::release(Source source) {
    for (std::size_t f = 0; f < size(); ++f) release(source, f);
}

void Stage::remap(std::vector<FixtureState> base, std::span<const std::optional<std::size_t>> previous) {
    assert(previous.size() == base.size());
    for (auto& layer : layers_) {
        std::vector<Held> moved(base.size());
        for (std::size_t i = 0; i < previous.size(); ++i) {
            if (!previous[i]) continue;
            assert(*previous[i] < layer.size());
            moved[i] = layer[*previous[i]];
        }
        layer = std::move(moved);
    }
    base_ = std::move(base);
}

std::optional<Source> Stage::controller(std::size_t fixture, Param param, Time now) const {
    assert(fixture < size());
    const auto i = static_cast<std::size_t>(param);
    if (held_of(Source::programmer, fixture).params.test(i)) return Source::programmer;
    std::optional<Source> best;
    Time best_time{};
    for (const Source s : {Source::playback, Source::network}) {
        const Held& h = held_of(s, fixture);
        if (!h.params.test(i)) continue;
        if (settings_.on_silence == Silence::release && silent(h, s, now)) continue;
        // Equal times go to the later source in this order: the network over playback.
        if (!best || h.changed[i] >= best_time) {
            best = s;
            best_time = h.changed[i];
        }
    }
    return best;
}

FixtureState Stage::resolve(std::size_t fixture, Time now) const {
    FixtureState state = base_[fixture];
    for (std::size_t i = 0; i < kParamCount; ++i) {
        const Param p = static_cast<Param>(i);
        if (const auto s = controller(fixture, p, now)) copy_param(p, held_of(*s, fixture).values, state);
    }
    return state;
}

std::vector<FixtureState> Stage::resolve(Time now) const {
    std::vector<FixtureState> states;
    states.reserve(size());
    for (std::size_t f = 0; f < size(); ++f) states.push_back(resolve(f, now));
    return states;
}

ParamSet Stage::held(Source source, std::size_t fixture) const { return held_of(source, fixture).params; }

}  // namespace previs
