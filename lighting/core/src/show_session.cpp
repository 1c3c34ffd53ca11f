#include "previs/core/show_session.hpp"

#include <algorithm>
#include <cassert>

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
      loaded_gobos_(show_.gobos.size()) {}

bool ShowSession::new_gobos() {
    const bool changed = show_.gobos.size() != loaded_gobos_;
    loaded_gobos_ = show_.gobos.size();
    return changed;
}

SessionChange ShowSession::follow(FixtureMapping previous, const Rig& before, Time now) {
    step_.rig_changed(show_, previous);
    cues_.rig_changed(previous, now);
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
    return change;
}

SessionChange ShowSession::undo(Time now) { return step_history(true, now); }
SessionChange ShowSession::redo(Time now) { return step_history(false, now); }

void ShowSession::commit(Time now) { history_.commit(capture(show_, cues_.list(), step_.stage(), now)); }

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
    history_ = History<ShowDocument>(capture(show_, cues_.list(), step_.stage(), now));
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

Result<std::size_t> ShowSession::record(std::optional<CueNumber> number, const PlaybackState& output, Time now,
                                        double t) {
    auto index = cues_.record(number, step_.stage(), step_.playback(), output, now, t, step_.recordable_effects());
    if (index) step_.clear_effects();
    return index;
}

}  // namespace previs
