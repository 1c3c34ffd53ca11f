#include "previs/core/cue_edit.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/rig_edit.hpp"  // fixtures_after

namespace previs {

namespace {

// Merges one fixture's values into a cue's list of fixtures, keeping it sorted by fixture.
void merge_into(std::vector<CueFixture>& fixtures, const CueFixture& v) {
    auto it = std::lower_bound(fixtures.begin(), fixtures.end(), v.fixture,
                               [](const CueFixture& a, std::size_t f) { return a.fixture < f; });
    if (it == fixtures.end() || it->fixture != v.fixture) it = fixtures.insert(it, CueFixture{v.fixture, {}, {}});
    // A feature `v` gives takes its reference to a preset, or none: what it had of the feature
    // from a preset gives way to the preset's values (a feature is a preset's or values, wholly).
    for (const Feature f : kFeatures) {
        if (!v.presets[f] && (v.params & feature_params(f)).none()) continue;
        if (v.presets[f]) it->params &= ~feature_params(f);
        it->presets[f] = v.presets[f];
    }
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (v.params.test(p)) copy_param(Param(p), v.values, it->values);
    it->params |= v.params;
}

std::size_t insertion_index(const CueList& list, CueNumber number) {
    return std::size_t(std::lower_bound(list.cues.begin(), list.cues.end(), number,
                                        [](const Cue& c, CueNumber n) { return c.number < n; }) -
                       list.cues.begin());
}

}  // namespace

std::vector<CueFixture> held_values(const Stage& stage, Source source, Stage::Time now) {
    std::vector<CueFixture> values;
    for (std::size_t f = 0; f < stage.size(); ++f) {
        const ParamSet params = stage.held(source, f);
        if (params.none()) continue;
        // What the fixture shows is the source's own value wherever the source is on top; the
        // programmer always is.
        values.push_back({f, params, stage.resolve(f, now)});
    }
    return values;
}

CueNumber next_cue_number(const CueList& list) {
    if (list.cues.empty()) return CueNumber::whole(1);
    return CueNumber::whole(list.cues.back().number.thousandths / 1000 + 1);
}

Result<std::size_t> record_cue(CueList& list, CueNumber number, std::span<const CueFixture> values,
                               std::span<const FixtureState> base) {
    if (list.find(number)) return fail("cue " + number.text() + " exists");
    const std::size_t index = insertion_index(list, number);
    Cue cue;
    cue.number = number;
    // A tracking list already shows the look of the cue before this one here (as recorded: a
    // move in black's preset is not a value that cue holds).
    std::optional<Look> before;
    if (list.mode == CueMode::tracking && index > 0) {
        CueList recorded = list;
        recorded.move_in_black = false;
        before = cue_look(recorded, index - 1, base);
    }
    for (const CueFixture& v : values) {
        CueFixture changed{v.fixture, {}, {}, v.presets};
        for (std::size_t p = 0; p < kParamCount; ++p) {
            if (!v.params.test(p)) continue;
            // A preset's values are recorded with their reference, even where they track in.
            const std::optional<Feature> feature = feature_of(Param(p));
            const bool by_preset = feature && v.presets[*feature];
            if (!by_preset && before && before->params[v.fixture].test(p) &&
                same_param(Param(p), before->values[v.fixture], v.values))
                continue;
            changed.params.set(p);
        }
        changed.values = v.values;
        if (changed.params.any() || changed.presets.any()) merge_into(cue.fixtures, changed);
    }
    list.cues.insert(list.cues.begin() + std::ptrdiff_t(index), std::move(cue));
    return index;
}

void update_cue(CueList& list, std::size_t cue, std::span<const CueFixture> values) {
    assert(cue < list.cues.size());
    for (const CueFixture& v : values) merge_into(list.cues[cue].fixtures, v);
}

Result<std::size_t> renumber_cue(CueList& list, std::size_t cue, CueNumber number) {
    assert(cue < list.cues.size());
    if (list.cues[cue].number == number) return cue;
    if (list.find(number)) return fail("cue " + number.text() + " exists");
    Cue moved = std::move(list.cues[cue]);
    list.cues.erase(list.cues.begin() + std::ptrdiff_t(cue));
    moved.number = number;
    const std::size_t index = insertion_index(list, number);
    list.cues.insert(list.cues.begin() + std::ptrdiff_t(index), std::move(moved));
    return index;
}

bool remap_cue_fixtures(std::vector<CueFixture>& fixtures, std::span<const std::optional<std::size_t>> previous) {
    const FixtureMapping now_at = fixtures_after(previous);
    std::vector<CueFixture> kept;
    kept.reserve(fixtures.size());
    for (CueFixture& v : fixtures) {
        const std::optional<std::size_t> at = v.fixture < now_at.size() ? now_at[v.fixture] : std::nullopt;
        if (!at) continue;
        v.fixture = *at;
        kept.push_back(std::move(v));
    }
    std::ranges::sort(kept, {}, &CueFixture::fixture);
    const bool dropped = kept.size() != fixtures.size();
    fixtures = std::move(kept);
    return dropped;
}

bool remap_cue_fixtures(CueList& list, std::span<const std::optional<std::size_t>> previous) {
    bool dropped = false;
    for (Cue& cue : list.cues) {
        dropped = remap_cue_fixtures(cue.fixtures, previous) || dropped;
        for (Effect& e : cue.effects) dropped = remap_effect_members(e, previous) || dropped;
    }
    return dropped;
}

}  // namespace previs
