#include "previs/core/show_session.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/cue_edit.hpp"  // held_values, remap_cue_fixtures
#include "previs/core/saved_camera.hpp"
#include "previs/core/text.hpp"

namespace previs {

std::vector<bool> follow_selection(const std::vector<bool>& selected, const SessionChange& change) {
    if (!change.rig) return selected;
    std::vector<bool> next(change.previous.size());
    if (change.reopened) return next;  // another show: nothing was selected in it
    for (std::size_t i = 0; i < next.size(); ++i) {
        const auto& p = change.previous[i];
        next[i] = !p || (*p < selected.size() && selected[*p]);
    }
    return next;
}

std::vector<bool> select_new_fixtures(const std::vector<bool>& selected, const SessionChange& change) {
    if (!change.rig || change.reopened) return follow_selection(selected, change);
    std::vector<bool> fresh(change.previous.size());
    bool any = false;
    for (std::size_t i = 0; i < fresh.size(); ++i) any |= fresh[i] = !change.previous[i].has_value();
    return any ? fresh : follow_selection(selected, change);
}

ShowSession::ShowSession(Show show, CueList cues, StageSettings settings, Time now)
    : show_(std::move(show)),
      cues_(std::move(cues)),
      settings_(settings),
      step_(show_, settings_),
      history_(capture(show_, cues_.list(), step_.stage(), now)),
      loaded_gobos_(show_.gobos.size()) {
    // A cue list read for this show has its presets' values already; one made elsewhere may not.
    cues_.resolve_presets(show_.rig, show_.presets);
    history_ = History<ShowDocument>(document(now));
}

ShowDocument ShowSession::document(Time now) const {
    ShowDocument d = capture(show_, cues_.list(), step_.stage(), now);
    carry_presets(d.programmer, applied_presets_);
    return d;
}

bool ShowSession::new_gobos() {
    const bool changed = show_.gobos.size() != loaded_gobos_;
    loaded_gobos_ = show_.gobos.size();
    return changed;
}

SessionChange ShowSession::follow(FixtureMapping previous, const Rig& before, Time now) {
    step_.rig_changed(show_, previous);
    cues_.rig_changed(previous, now);
    remap_cue_fixtures(applied_presets_, previous);
    // A fixture re-hung aims at a position preset's points anew.
    presets_changed(now);
    show_clock_.changed(now);
    SessionChange change{.previous = std::move(previous), .rig = true, .gobos = new_gobos()};
    for (std::size_t i = 0; i < change.previous.size(); ++i)
        if (const auto& p = change.previous[i]; p && before.fixtures[*p].number != show_.rig.fixtures[i].number)
            change.renumbered = true;
    // The cue file names fixtures by number: a renumbered fixture changes it too.
    if (change.renumbered && !cues_.list().cues.empty()) cues_.autosave().changed(now, AutosaveClock::Urgency::now);
    return change;
}

SessionChange ShowSession::apply(RigEdit edit, Time now) {
    const Rig before = show_.rig;
    FixtureMapping previous = apply_rig_edit(show_, std::move(edit));
    return follow(std::move(previous), before, now);
}

void ShowSession::set_looks(std::vector<FixtureState> looks, Time now) {
    assert(looks.size() == show_.rig.fixtures.size());
    show_.fixture_states = std::move(looks);
    FixtureMapping same(show_.rig.fixtures.size());
    for (std::size_t i = 0; i < same.size(); ++i) same[i] = i;
    step_.rig_changed(show_, same);
    show_clock_.changed(now);
}

SessionChange ShowSession::step_history(bool undo, Time now) {
    commit(now);
    const std::optional<ShowDocument> document = undo ? history_.undo() : history_.redo();
    if (!document) return {.previous = {}, .gobos = new_gobos()};
    const Rig before = show_.rig;
    CueList list = cues_.list();
    FixtureMapping previous = restore(*document, show_, list);
    SessionChange change = follow(std::move(previous), before, now);
    if (list != cues_.list()) cues_.replace(std::move(list), now);
    hold_programmer(step_.stage(), document->programmer, now);
    // What the programmer held of presets then, as references with their values.
    applied_presets_.clear();
    for (const CueFixture& held : document->programmer) {
        if (!held.presets.any()) continue;
        CueFixture applied = held;
        applied.params.reset();
        for (const Feature f : kFeatures)
            if (held.presets[f]) applied.params |= held.params & feature_params(f);
        applied_presets_.push_back(applied);
    }
    return change;
}

SessionChange ShowSession::undo(Time now) { return step_history(true, now); }
SessionChange ShowSession::redo(Time now) { return step_history(false, now); }

void ShowSession::commit(Time now) { history_.commit(document(now)); }

Result<SessionChange> ShowSession::import(Show imported, Time now) {
    const std::vector<Fixture>& had = show_.rig.fixtures;
    const std::vector<Fixture>& has = imported.rig.fixtures;
    const bool appends = has.size() >= had.size() && std::equal(had.begin(), had.end(), has.begin()) &&
                         imported.rig.types.size() >= show_.rig.types.size() &&
                         std::equal(show_.rig.types.begin(), show_.rig.types.end(), imported.rig.types.begin());
    if (!appends) return fail("import: the imported show does not keep this show's rig (it must only add fixtures)");
    FixtureMapping previous(has.size());
    for (std::size_t i = 0; i < had.size(); ++i) previous[i] = i;
    const Rig before = show_.rig;
    show_.rig = std::move(imported.rig);
    show_.fixture_states = std::move(imported.fixture_states);
    show_.type_refs = std::move(imported.type_refs);
    show_.gobos = std::move(imported.gobos);
    show_.venue = std::move(imported.venue);
    SessionChange change = follow(std::move(previous), before, now);
    change.venue = true;
    return change;
}

SessionChange ShowSession::recover(Show show, std::optional<CueList> cues, Time now) {
    show_ = std::move(show);
    if (cues) cues_ = CueSession(std::move(*cues));
    step_ = FrameStep(show_, settings_);
    applied_presets_.clear();
    history_ = History<ShowDocument>(document(now));
    show_clock_ = {};
    show_clock_.changed(now);
    show_clock_.autosaved();  // it is the autosave
    loaded_gobos_ = show_.gobos.size();
    FixtureMapping none(show_.rig.fixtures.size());
    return {.previous = std::move(none), .rig = true, .gobos = true, .venue = true, .reopened = true};
}

Result<void> ShowSession::save_show(SessionStore& store) {
    if (auto saved = store.save_show(show_); !saved) return saved;
    show_clock_.saved();
    return {};
}

Result<void> ShowSession::save_cues(SessionStore& store) {
    if (auto saved = store.save_cues(cues_.list(), show_.rig); !saved) return saved;
    cues_.autosave().saved();
    return {};
}

namespace {

// One document's autosave through `write`, when its clock has it due (or, closing, pending).
template <class Write>
Result<void> autosave_one(AutosaveClock& clock, ShowSession::Time now, bool closing, Write write) {
    if (closing ? !clock.pending() : !clock.due(now)) return {};
    if (auto saved = write(); !saved) {
        clock.autosave_failed(now);  // again later, not every frame
        return saved;
    }
    clock.autosaved();
    return {};
}

}  // namespace

Result<void> ShowSession::autosave(SessionStore& store, Time now, bool closing) {
    auto show = autosave_one(show_clock_, now, closing, [&] { return store.autosave_show(show_); });
    auto cues =
        autosave_one(cues_.autosave(), now, closing, [&] { return store.autosave_cues(cues_.list(), show_.rig); });
    return show ? cues : show;
}


}  // namespace previs

namespace previs {

Result<std::size_t> ShowSession::record(std::optional<CueNumber> number, const PlaybackState& output, Time now,
                                        double t) {
    auto index =
        cues_.record(number, stage(), playback(), output, now, t, applied_presets_, step_.recordable_effects());
    if (index) {
        applied_presets_.clear();  // the programmer is released: its values, references and effects
        step_.clear_effects();
    }
    return index;
}

Result<void> ShowSession::update(std::size_t cue, Time now) {
    auto updated = cues_.update(cue, stage(), now, applied_presets_, step_.recordable_effects());
    if (updated) {
        applied_presets_.clear();
        step_.clear_effects();
    }
    return updated;
}

Result<void> ShowSession::edited(Result<void> result, Time now) {
    if (result) show_clock_.changed(now);
    return result;
}

Result<void> ShowSession::store_group(int number, std::span<const CellRef> members, Time now) {
    return edited(previs::store_group(show_.groups, show_.rig, number, members), now);
}

Result<void> ShowSession::delete_group(int number, Time now) {
    return edited(previs::delete_group(show_.groups, number), now);
}

Result<void> ShowSession::rename_group(int number, std::string name, Time now) {
    if (auto ok = check_name("a group name", name); !ok) return ok;
    return edited(previs::rename_group(show_.groups, number, std::move(name)), now);
}

Result<void> ShowSession::save_camera(Camera camera, Time now) {
    return edited(previs::save_camera(show_, std::move(camera)), now);
}

Result<void> ShowSession::delete_saved_camera(const std::string& name, Time now) {
    return edited(previs::delete_saved_camera(show_, name), now);
}

Result<void> ShowSession::move_group_member(int number, std::size_t from, std::size_t to, Time now) {
    return edited(previs::move_group_member(show_.groups, number, from, to), now);
}

namespace {

// The fixtures of `selection`, each in the rig; refused naming the first that is not.
Result<std::vector<std::size_t>> fixtures_in(const Rig& rig, std::span<const CellRef> selection) {
    if (selection.empty()) return fail("the selection is empty");
    std::vector<std::size_t> fixtures = selected_fixtures(selection);
    for (const std::size_t f : fixtures)
        if (f >= rig.fixtures.size()) return fail("no fixture at index " + std::to_string(f) + " in the rig");
    return fixtures;
}

// The programmer's preset entry of `fixture` in `applied` (ascending), made if missing.
CueFixture& applied_entry(std::vector<CueFixture>& applied, std::size_t fixture) {
    auto it = std::lower_bound(applied.begin(), applied.end(), fixture,
                               [](const CueFixture& a, std::size_t f) { return a.fixture < f; });
    if (it == applied.end() || it->fixture != fixture) it = applied.insert(it, CueFixture{fixture, {}, {}});
    return *it;
}

// `applied`'s entry of a fixture now takes `given` of preset `number` for `feature`.
void note_applied(std::vector<CueFixture>& applied, std::size_t fixture, Feature feature, int number,
                  const PresetValues& given) {
    CueFixture& a = applied_entry(applied, fixture);
    a.params &= ~feature_params(feature);
    a.params |= given.params;
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (given.params.test(p)) copy_param(Param(p), given.values, a.values);
    a.presets[feature] = number;
}

}  // namespace

void ShowSession::presets_changed(Time now) {
    cues_.resolve_presets(show_.rig, show_.presets);
    // The programmer's values of presets: those it still holds follow the presets; those changed
    // since are its own.
    std::vector<CueFixture> held = held_values(stage(), Source::programmer, now);
    carry_presets(held, applied_presets_);
    std::vector<CueFixture> applied;
    for (const CueFixture& h : held) {
        for (const Feature f : kFeatures) {
            if (!h.presets[f]) continue;
            const Preset* preset = find_preset(show_.presets, f, *h.presets[f]);
            if (!preset) continue;
            const auto given = preset_values(*preset, show_.rig, h.fixture);
            const ParamSet now_given = given ? given->params : ParamSet{};
            stage().release(Source::programmer, h.fixture, h.params & feature_params(f) & ~now_given);
            if (!given) continue;
            stage().set(Source::programmer, h.fixture, given->params, given->values, now);
            note_applied(applied, h.fixture, f, *h.presets[f], *given);
        }
    }
    applied_presets_ = std::move(applied);
}

Result<void> ShowSession::apply_preset(Feature feature, int number, std::span<const CellRef> selection, Time now) {
    const Preset* preset = find_preset(show_.presets, feature, number);
    if (!preset) return fail("no " + preset_text(feature, number));
    auto fixtures = fixtures_in(show_.rig, selection);
    if (!fixtures) return std::unexpected(fixtures.error());
    std::vector<std::pair<std::size_t, PresetValues>> given;
    for (const std::size_t f : *fixtures)
        if (auto v = preset_values(*preset, show_.rig, f)) given.emplace_back(f, *v);
    if (given.empty()) return fail(preset_text(feature, number) + " gives the selection nothing");
    for (const auto& [f, v] : given) {
        stage().set(Source::programmer, f, v.params, v.values, now);
        note_applied(applied_presets_, f, feature, number, v);
    }
    return {};
}

Result<void> ShowSession::store_preset(Feature feature, int number, std::span<const CellRef> selection, Time now,
                                       PresetStore how) {
    auto fixtures = fixtures_in(show_.rig, selection);
    if (!fixtures) return std::unexpected(fixtures.error());
    Preset stored{.feature = feature, .number = number};
    for (const std::size_t f : *fixtures) {
        const ParamSet held = stage().held(Source::programmer, f) & feature_params(feature);
        if (held.none()) continue;
        const FixtureState shown = stage().resolve(f, now);
        PresetValue value{.params = held};
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (held.test(p)) copy_param(Param(p), shown, value.values);
        const std::size_t type = show_.rig.fixtures[f].type;
        if (!how.per_type) stored.fixtures.push_back({f, value});
        else if (std::ranges::find(stored.types, type, &TypePresetValue::type) == stored.types.end())
            stored.types.push_back({type, value});
    }
    if (stored.fixtures.empty() && stored.types.empty())
        return fail("the programmer holds no " + std::string(feature_name(feature)) + " values for the selection");
    std::ranges::sort(stored.fixtures, {}, &FixturePresetValue::fixture);
    std::ranges::sort(stored.types, {}, &TypePresetValue::type);
    if (const Preset* had = find_preset(show_.presets, feature, number)) stored.name = had->name;
    auto ok = how.merge ? merge_preset(show_.presets, show_.rig, stored)
                        : previs::set_preset(show_.presets, show_.rig, stored);
    if (!ok) return ok;
    // As on a console, the programmer's values are the preset's now: record refers to it.
    const Preset& preset = *find_preset(show_.presets, feature, number);
    for (const std::size_t f : *fixtures)
        if (auto given = preset_values(preset, show_.rig, f))
            note_applied(applied_presets_, f, feature, number, *given);
    presets_changed(now);
    show_clock_.changed(now);
    return {};
}

Result<void> ShowSession::store_position_points(int number, std::span<const CellRef> selection,
                                                std::span<const glm::vec3> points, Time now) {
    Preset stored{.feature = Feature::position, .number = number};
    if (selection.empty()) {
        if (points.size() != 1) return fail("give one point for every fixture");
        stored.point = points.front();
    } else {
        auto fixtures = fixtures_in(show_.rig, selection);
        if (!fixtures) return std::unexpected(fixtures.error());
        if (points.size() != 1 && points.size() != fixtures->size())
            return fail("give one point, or one for each of the " + std::to_string(fixtures->size()) + " fixtures");
        for (std::size_t i = 0; i < fixtures->size(); ++i)
            stored.fixtures.push_back({(*fixtures)[i], PresetValue{.point = points[points.size() == 1 ? 0 : i]}});
        std::ranges::sort(stored.fixtures, {}, &FixturePresetValue::fixture);
    }
    if (auto ok = merge_preset(show_.presets, show_.rig, stored); !ok) return ok;
    presets_changed(now);
    show_clock_.changed(now);
    return {};
}

Result<void> ShowSession::set_preset(Preset preset, Time now) {
    if (auto ok = previs::set_preset(show_.presets, show_.rig, std::move(preset)); !ok) return ok;
    presets_changed(now);
    show_clock_.changed(now);
    return {};
}

Result<void> ShowSession::delete_preset(Feature feature, int number, Time now) {
    if (auto ok = previs::delete_preset(show_.presets, feature, number); !ok) return ok;
    cues_.unlink_preset(feature, number, now);
    if (feature == Feature::position) step_.unlink_preset(number);
    for (CueFixture& a : applied_presets_)
        if (a.presets[feature] == number) {
            a.presets[feature].reset();
            a.params &= ~feature_params(feature);
        }
    std::erase_if(applied_presets_, [](const CueFixture& a) { return !a.presets.any(); });
    show_clock_.changed(now);
    return {};
}

Result<void> ShowSession::rename_preset(Feature feature, int number, std::string name, Time now) {
    if (auto ok = check_name("a preset name", name); !ok) return ok;
    return edited(previs::rename_preset(show_.presets, feature, number, std::move(name)), now);
}

}  // namespace previs
