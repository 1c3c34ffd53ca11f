#include "previs/core/preset.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>

#include "previs/core/aim.hpp"
#include "previs/core/rig_edit.hpp"  // fixtures_after
#include "previs/core/text.hpp"

namespace previs {

namespace {

bool before(const Preset& p, Feature feature, int number) {
    return p.feature != feature ? p.feature < feature : p.number < number;
}

std::vector<Preset>::iterator preset_at(std::vector<Preset>& presets, Feature feature, int number) {
    return std::lower_bound(presets.begin(), presets.end(), 0,
                            [&](const Preset& p, int) { return before(p, feature, number); });
}

Result<std::vector<Preset>::iterator> existing(std::vector<Preset>& presets, Feature feature, int number) {
    const auto it = preset_at(presets, feature, number);
    if (it == presets.end() || it->feature != feature || it->number != number)
        return fail("no " + preset_text(feature, number));
    return it;
}

std::string number_text(float v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return ec == std::errc() ? std::string(buffer, end) : "?";
}

Result<void> check_point(const glm::vec3& point) {
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(point[i]) <= kMaxCoordinate))
            return fail("point " + number_text(point[i]) + " is out of range [-" + number_text(kMaxCoordinate) + ", " +
                        number_text(kMaxCoordinate) + "] m");
    return {};
}

// One value's params within its type's ranges and wheels (the cue file's rules).
Result<void> check_value(const PresetValue& v, Feature feature, const FixtureType& type) {
    if ((v.params & ~feature_params(feature)).any()) {
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (v.params.test(p) && !feature_params(feature).test(p))
                return fail(std::string(param_name(Param(p))) + " is not a " + std::string(feature_name(feature)) +
                            " attribute");
    }
    if (v.point) {
        if (feature != Feature::position) return fail("only a position preset holds points");
        if (v.params.any()) return fail("give a point or Pan and Tilt, not both");
        if (auto ok = check_point(*v.point); !ok) return ok;
    }
    for (std::size_t p = 0; p < kParamCount; ++p) {
        if (!v.params.test(p)) continue;
        const ParamTraits& t = kParams[p];
        if (t.hazer_only && !(type.haze_percent > 0.0f)) return fail(std::string(t.name) + ": not a hazer");
        if (t.range) {
            const glm::vec2 range = t.range(type);
            const float value = t.value(v.values);
            if (!(value >= range.x && value <= range.y))
                return fail(std::string(t.name) + " " + number_text(value) + " is out of range [" +
                            number_text(range.x) + ", " + number_text(range.y) + "]");
        }
        if (t.wheel != TypeWheel::none) {
            const Wheel* wheel = type_wheel(type, t.wheel);
            const int slot = t.slot ? t.slot(v.values) : 0;
            if (!wheel && (t.blend != Blend::rgb || slot != 0))
                return fail(std::string(t.name) + ": the type lacks the wheel");
            if (wheel && (slot < 0 || std::size_t(slot) >= wheel->slots.size()))
                return fail(std::string(t.name) + " slot " + std::to_string(slot) + " is not on the wheel");
        }
    }
    return {};
}

// The values `v` gives a fixture.
std::optional<PresetValues> values_for(const PresetValue& v, const Fixture& fixture, const FixtureType& type) {
    if (!v.point) return PresetValues{v.params, v.values};
    const auto aimed = aim_at(fixture, type, *v.point, PanTilt{});
    if (!aimed) return std::nullopt;
    PresetValues out{param_bit(Param::Pan) | param_bit(Param::Tilt), {}};
    out.values.pan_deg = aimed->pan_deg;
    out.values.tilt_deg = aimed->tilt_deg;
    return out;
}

template <class Entry, class Key>
Entry* entry_for(std::vector<Entry>& entries, Key Entry::*key, std::size_t at) {
    for (Entry& e : entries)
        if (e.*key == at) return &e;
    return nullptr;
}

}  // namespace

std::string preset_text(Feature feature, int number) {
    return std::string(feature_name(feature)) + " preset " + std::to_string(number);
}

const Preset* find_preset(std::span<const Preset> presets, Feature feature, int number) {
    for (const Preset& p : presets)
        if (p.feature == feature && p.number == number) return &p;
    return nullptr;
}

std::optional<PresetValues> preset_values(const Preset& preset, const Rig& rig, std::size_t fixture) {
    assert(fixture < rig.fixtures.size());
    const Fixture& f = rig.fixtures[fixture];
    const FixtureType& type = rig.types[f.type];
    for (const FixturePresetValue& v : preset.fixtures)
        if (v.fixture == fixture) return values_for(v.value, f, type);
    for (const TypePresetValue& v : preset.types)
        if (v.type == f.type) return values_for(v.value, f, type);
    if (preset.point) return values_for(PresetValue{.point = preset.point}, f, type);
    return std::nullopt;
}

std::optional<glm::vec3> preset_point(const Preset& preset, const Rig& rig, std::size_t fixture) {
    assert(fixture < rig.fixtures.size());
    for (const FixturePresetValue& v : preset.fixtures)
        if (v.fixture == fixture) return v.value.point;
    const std::size_t type = rig.fixtures[fixture].type;
    for (const TypePresetValue& v : preset.types)
        if (v.type == type) return v.value.point;
    return preset.point;
}

Result<void> check_preset(const Preset& preset, const Rig& rig) {
    const std::string name = preset_text(preset.feature, preset.number);
    if (preset.number < 1 || preset.number > kMaxPresetNumber)
        return fail(name + " is out of range [1, " + std::to_string(kMaxPresetNumber) + "]");
    if (preset.point && preset.feature != Feature::position)
        return fail(name + ": only a position preset holds points");
    if (preset.point)
        if (auto ok = check_point(*preset.point); !ok) return fail(name + ": " + ok.error().message);
    for (std::size_t i = 0; i < preset.fixtures.size(); ++i) {
        const FixturePresetValue& v = preset.fixtures[i];
        if (v.fixture >= rig.fixtures.size())
            return fail(name + ": no fixture at index " + std::to_string(v.fixture) + " in the rig");
        const Fixture& f = rig.fixtures[v.fixture];
        if (i > 0 && !(preset.fixtures[i - 1].fixture < v.fixture))
            return fail(name + ": fixture " + std::to_string(f.number) + " is out of order or given twice");
        if (auto ok = check_value(v.value, preset.feature, rig.types[f.type]); !ok)
            return fail(name + ": fixture " + std::to_string(f.number) + ": " + ok.error().message);
    }
    for (std::size_t i = 0; i < preset.types.size(); ++i) {
        const TypePresetValue& v = preset.types[i];
        if (v.type >= rig.types.size())
            return fail(name + ": no fixture type at index " + std::to_string(v.type) + " in the rig");
        const std::string type = "fixture type " + in_quotes(rig.types[v.type].name);
        if (i > 0 && !(preset.types[i - 1].type < v.type)) return fail(name + ": " + type + " is given twice");
        if (auto ok = check_value(v.value, preset.feature, rig.types[v.type]); !ok)
            return fail(name + ": " + type + ": " + ok.error().message);
    }
    return {};
}

Result<void> set_preset(std::vector<Preset>& presets, const Rig& rig, Preset preset) {
    if (auto ok = check_preset(preset, rig); !ok) return ok;
    auto it = preset_at(presets, preset.feature, preset.number);
    if (it != presets.end() && it->feature == preset.feature && it->number == preset.number) *it = std::move(preset);
    else presets.insert(it, std::move(preset));
    return {};
}

Result<void> merge_preset(std::vector<Preset>& presets, const Rig& rig, const Preset& preset) {
    Preset merged = preset;
    if (const Preset* had = find_preset(presets, preset.feature, preset.number)) {
        merged = *had;
        for (const FixturePresetValue& v : preset.fixtures) {
            if (FixturePresetValue* e = entry_for(merged.fixtures, &FixturePresetValue::fixture, v.fixture))
                e->value = v.value;
            else merged.fixtures.push_back(v);
        }
        for (const TypePresetValue& v : preset.types) {
            if (TypePresetValue* e = entry_for(merged.types, &TypePresetValue::type, v.type)) e->value = v.value;
            else merged.types.push_back(v);
        }
        if (preset.point) merged.point = preset.point;
        if (!preset.name.empty()) merged.name = preset.name;
        std::ranges::sort(merged.fixtures, {}, &FixturePresetValue::fixture);
        std::ranges::sort(merged.types, {}, &TypePresetValue::type);
    }
    return set_preset(presets, rig, std::move(merged));
}

Result<void> delete_preset(std::vector<Preset>& presets, Feature feature, int number) {
    auto it = existing(presets, feature, number);
    if (!it) return std::unexpected(it.error());
    presets.erase(*it);
    return {};
}

Result<void> rename_preset(std::vector<Preset>& presets, Feature feature, int number, std::string name) {
    auto it = existing(presets, feature, number);
    if (!it) return std::unexpected(it.error());
    (*it)->name = std::move(name);
    return {};
}

bool remap_presets(std::vector<Preset>& presets, std::span<const std::optional<std::size_t>> previous) {
    const FixtureMapping now_at = fixtures_after(previous);
    bool dropped = false;
    for (Preset& p : presets) {
        std::vector<FixturePresetValue> kept;
        for (FixturePresetValue v : p.fixtures) {
            if (v.fixture >= now_at.size() || !now_at[v.fixture]) {
                dropped = true;
                continue;
            }
            v.fixture = *now_at[v.fixture];
            kept.push_back(v);
        }
        std::ranges::sort(kept, {}, &FixturePresetValue::fixture);
        p.fixtures = std::move(kept);
    }
    return dropped;
}

std::optional<std::pair<Feature, int>> missing_preset(const PresetRefs& refs, std::span<const Preset> presets) {
    for (const Feature f : kFeatures)
        if (refs[f] && !find_preset(presets, f, *refs[f])) return std::pair{f, *refs[f]};
    return std::nullopt;
}

bool resolve_presets(CueFixture& entry, const Rig& rig, std::span<const Preset> presets) {
    const CueFixture was = entry;
    for (const Feature f : kFeatures) {
        if (!entry.presets[f]) continue;
        const Preset* preset = find_preset(presets, f, *entry.presets[f]);
        if (!preset) continue;
        entry.params &= ~feature_params(f);
        const auto given = preset_values(*preset, rig, entry.fixture);
        if (!given) continue;
        entry.params |= given->params;
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (given->params.test(p)) copy_param(Param(p), given->values, entry.values);
    }
    if (entry.params != was.params) return true;
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (entry.params.test(p) && !same_param(Param(p), entry.values, was.values)) return true;
    return false;
}

bool resolve_presets(std::vector<CueFixture>& fixtures, const Rig& rig, std::span<const Preset> presets) {
    bool changed = false;
    for (CueFixture& entry : fixtures)
        if (entry.presets.any()) changed = resolve_presets(entry, rig, presets) || changed;
    return changed;
}

bool resolve_presets(CueList& list, const Rig& rig, std::span<const Preset> presets) {
    bool changed = false;
    for (Cue& cue : list.cues) changed = resolve_presets(cue.fixtures, rig, presets) || changed;
    return changed;
}

bool unlink_preset(CueList& list, Feature feature, int number) {
    bool any = false;
    for (Cue& cue : list.cues) {
        for (CueFixture& entry : cue.fixtures)
            if (entry.presets[feature] == number) {
                entry.presets[feature].reset();
                any = true;
            }
        if (feature == Feature::position)
            for (Effect& e : cue.effects)
                if (e.around_preset == number) {
                    e.around_preset.reset();
                    any = true;
                }
    }
    return any;
}

void carry_presets(std::vector<CueFixture>& held, std::span<const CueFixture> applied) {
    for (CueFixture& entry : held) {
        const auto a = std::ranges::find(applied, entry.fixture, &CueFixture::fixture);
        if (a == applied.end()) continue;
        for (const Feature f : kFeatures) {
            if (!a->presets[f]) continue;
            const ParamSet mask = feature_params(f);
            bool same = (entry.params & mask) == (a->params & mask);
            for (std::size_t p = 0; same && p < kParamCount; ++p)
                if (mask.test(p) && entry.params.test(p)) same = same_param(Param(p), entry.values, a->values);
            if (same) entry.presets[f] = a->presets[f];
        }
    }
}

}  // namespace previs
