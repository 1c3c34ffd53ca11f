// Cue numbers and the looks cues ask for: tracking, cue-only and move-in-black. The semantics in
// full are at the top of playback.cpp.
#include "previs/core/cue.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>

namespace previs {

namespace {

bool all_digits(std::string_view s) {
    return !s.empty() && std::ranges::all_of(s, [](char c) { return c >= '0' && c <= '9'; });
}

template <typename F>
void for_each_param(ParamSet set, F&& f) {
    for (unsigned long bits = set.to_ulong(); bits != 0; bits &= bits - 1)
        f(static_cast<Param>(std::countr_zero(bits)));
}

// The cue's record of `fixture`, if any. Records are ascending and unique, so the one for fixture
// f sits at index f or before; a cue recording the whole rig has it exactly there.
const CueFixture* record_of(const Cue& cue, std::size_t fixture) {
    const std::vector<CueFixture>& records = cue.fixtures;
    if (fixture < records.size() && records[fixture].fixture == fixture) return &records[fixture];
    const auto end = records.begin() + static_cast<std::ptrdiff_t>(std::min(fixture + 1, records.size()));
    const auto it = std::lower_bound(records.begin(), end, fixture,
                                     [](const CueFixture& r, std::size_t f) { return r.fixture < f; });
    return it != end && it->fixture == fixture ? &*it : nullptr;
}

void apply(const Cue& cue, std::size_t fixture, FixtureLook& look) {
    const CueFixture* r = record_of(cue, fixture);
    if (!r) return;
    for_each_param(r->params, [&](Param p) { copy_param(p, r->values, look.values); });
    look.params |= r->params;
}

ParamSet not_intensity() {
    ParamSet set;
    for (std::size_t i = 0; i < kParamCount; ++i)
        if (param_group(static_cast<Param>(i)) != ParamGroup::intensity) set.set(i);
    return set;
}

// Dark in `look` and lit in `next` (the next cue's plain look): take next's position, colour and
// beam now.
void move_in_black(FixtureLook& look, const FixtureLook& next) {
    static const ParamSet kPresets = not_intensity();
    if (look.values.dimmer != 0.0f || !(next.values.dimmer > 0.0f)) return;
    const ParamSet moved = next.params & kPresets;
    for_each_param(moved, [&](Param p) { copy_param(p, next.values, look.values); });
    look.params |= moved;
    look.moved_in_black = moved;
}

}  // namespace

std::optional<CueNumber> CueNumber::parse(std::string_view text) {
    const std::size_t dot = text.find('.');
    const std::string_view whole = text.substr(0, dot);
    const std::string_view decimals = dot == std::string_view::npos ? std::string_view{} : text.substr(dot + 1);
    if (!all_digits(whole)) return std::nullopt;
    if (dot != std::string_view::npos && (!all_digits(decimals) || decimals.size() > 3)) return std::nullopt;
    constexpr long long kMax = std::numeric_limits<int>::max();
    long long value = 0;
    for (char c : whole) {
        value = value * 10 + (c - '0');
        if (value * 1000 > kMax) return std::nullopt;
    }
    value *= 1000;
    long long scale = 100;
    for (char c : decimals) {
        value += (c - '0') * scale;
        scale /= 10;
    }
    if (value > kMax) return std::nullopt;
    return CueNumber{static_cast<int>(value)};
}

std::string CueNumber::text() const {
    assert(thousandths >= 0 && "cue numbers are not negative");
    std::string s = std::to_string(thousandths / 1000);
    int decimals = thousandths % 1000;
    if (decimals == 0) return s;
    int digits = 3;
    while (decimals % 10 == 0) {
        decimals /= 10;
        --digits;
    }
    const std::string d = std::to_string(decimals);
    return s + '.' + std::string(static_cast<std::size_t>(digits) - d.size(), '0') + d;
}

double Cue::duration_s() const {
    double d = 0.0;
    for (std::size_t g = 0; g < group_timing.size(); ++g)
        d = std::max(d, timing_of(static_cast<ParamGroup>(g)).end_s());
    return d;
}

std::optional<std::size_t> CueList::find(CueNumber number) const {
    const auto it = std::ranges::lower_bound(cues, number, {}, &Cue::number);
    if (it == cues.end() || it->number != number) return std::nullopt;
    return static_cast<std::size_t>(it - cues.begin());
}

void fixture_looks(const CueList& list, std::span<const std::size_t> cues, std::size_t fixture,
                   const FixtureState& base, std::span<FixtureLook> out) {
    assert(out.size() == cues.size());
    assert(std::ranges::is_sorted(cues) && std::ranges::adjacent_find(cues) == cues.end());
    if (cues.empty()) return;
    assert(cues.back() < list.cues.size() && "no such cue");
    const bool mib = list.move_in_black;
    if (list.mode == CueMode::tracking) {
        // One walk up the list: each cue's plain look is the one before plus its own records.
        FixtureLook acc{{}, base, {}};
        const std::size_t last = std::min(cues.back() + (mib ? 1 : 0), list.cues.size() - 1);
        std::size_t j = 0;  // the next entry of `out`
        for (std::size_t c = 0; c <= last; ++c) {
            apply(list.cues[c], fixture, acc);
            if (mib && j > 0 && cues[j - 1] + 1 == c) move_in_black(out[j - 1], acc);
            if (j < cues.size() && cues[j] == c) out[j++] = acc;
        }
        return;
    }
    for (std::size_t j = 0; j < cues.size(); ++j) {
        out[j] = {{}, base, {}};
        apply(list.cues[cues[j]], fixture, out[j]);
        if (mib && cues[j] + 1 < list.cues.size()) {
            FixtureLook next{{}, base, {}};
            apply(list.cues[cues[j] + 1], fixture, next);
            move_in_black(out[j], next);
        }
    }
}

std::vector<Look> cue_looks(const CueList& list, std::span<const std::size_t> cues,
                            std::span<const FixtureState> base) {
    for ([[maybe_unused]] const Cue& cue : list.cues)
        assert((cue.fixtures.empty() || cue.fixtures.back().fixture < base.size()) &&
               "a cue records a fixture the rig does not have");
    std::vector<std::size_t> unique(cues.begin(), cues.end());
    std::ranges::sort(unique);
    const auto [last, end] = std::ranges::unique(unique);
    unique.erase(last, end);

    std::vector<Look> looks(unique.size());
    for (Look& look : looks) {
        look.params.resize(base.size());
        look.values.resize(base.size());
        look.moved_in_black.resize(base.size());
    }
    std::vector<FixtureLook> one(unique.size());
    for (std::size_t f = 0; f < base.size(); ++f) {
        fixture_looks(list, unique, f, base[f], one);
        for (std::size_t j = 0; j < unique.size(); ++j) {
            looks[j].params[f] = one[j].params;
            looks[j].values[f] = one[j].values;
            looks[j].moved_in_black[f] = one[j].moved_in_black;
        }
    }

    std::vector<Look> out;
    out.reserve(cues.size());
    for (std::size_t k : cues)
        out.push_back(looks[static_cast<std::size_t>(std::ranges::lower_bound(unique, k) - unique.begin())]);
    return out;
}

Look cue_look(const CueList& list, std::size_t cue, std::span<const FixtureState> base) {
    return std::move(cue_looks(list, std::span(&cue, 1), base).front());
}

}  // namespace previs

namespace previs {

std::vector<CueEffectRef> cue_effects(const CueList& list, std::size_t cue) {
    assert(cue < list.cues.size());
    std::vector<CueEffectRef> running;
    const auto stop = [&](int number) {
        std::erase_if(running,
                      [&](const CueEffectRef& r) { return list.cues[r.cue].effects[r.effect].number == number; });
    };
    const std::size_t first = list.mode == CueMode::tracking ? 0 : cue;
    for (std::size_t k = first; k <= cue; ++k) {
        const Cue& c = list.cues[k];
        for (const int n : c.stop_effects) stop(n);
        for (std::size_t e = 0; e < c.effects.size(); ++e) {
            stop(c.effects[e].number);
            running.push_back({k, e});
        }
    }
    std::ranges::sort(running, {}, [&](const CueEffectRef& r) { return list.cues[r.cue].effects[r.effect].number; });
    return running;
}

}  // namespace previs
