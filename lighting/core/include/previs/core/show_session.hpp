// One show being worked on, the same for the window, `serve`, the stills and the replays: the show,
// its cue list, the stage with the programmer, the edit history and the autosave clocks, and the
// frame step. Every change goes through it and answers what changed (SessionChange), so that every
// caller (a panel, the command line, the network) reacts to one answer. The clock is injected:
// every call takes the time it is made. Files are a SessionStore's (previs::io's SessionFiles).
#pragma once

#include <optional>
#include <span>
#include <string>

#include "previs/core/autosave_clock.hpp"
#include "previs/core/cue_session.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/group.hpp"
#include "previs/core/history.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/show.hpp"
#include "previs/core/show_document.hpp"

namespace previs {

// What a change did, for whoever holds something built on the show.
struct SessionChange {
    // The rig changed: previous[i] is the index rig fixture i had before (nullopt: new). Empty when
    // the rig is as it was. A selection follows it (follow_selection).
    FixtureMapping previous;
    bool rig = false;
    bool renumbered = false;  // a surviving fixture got another number (the cue file changed)
    bool gobos = false;       // the show has gobo images the renderer does not have yet
    bool venue = false;       // the venue (its geometry and cameras) is another
    bool reopened = false;    // a recovery: the whole show is another, nothing survives

    // Whether the renderer must load the show again.
    bool reload() const { return gobos || venue || reopened; }
};

// A selection of rig fixtures (one flag each) after `change`: the fixtures keep theirs and new ones
// (added, retyped or brought back) are selected too; after a recovery none. Unchanged when the rig
// did not change.
std::vector<bool> follow_selection(const std::vector<bool>& selected, const SessionChange& change);
// The window's selection after `change`: fixtures new to the rig (patched, retyped or brought back)
// become the selection, to hang or set next, instead of joining it; without new ones (and after a
// recovery) as follow_selection.
std::vector<bool> select_new_fixtures(const std::vector<bool>& selected, const SessionChange& change);

// Where a session's show and cue list are kept: previs::io's files, or a test's memory. Saving
// discards the autosave; each call is all or nothing.
class SessionStore {
public:
    virtual ~SessionStore() = default;
    virtual Result<void> save_show(const Show& show) = 0;
    virtual Result<void> autosave_show(const Show& show) = 0;
    virtual Result<void> save_cues(const CueList& cues, const Rig& rig) = 0;
    virtual Result<void> autosave_cues(const CueList& cues, const Rig& rig) = 0;
};

// How ShowSession::store_preset stores the programmer's values.
struct PresetStore {
    bool merge = true;      // into an existing preset, its other fixtures and types kept; false: replacing it
    bool per_type = false;  // one value per fixture type instead of per fixture
};

class ShowSession {
public:
    using Time = Stage::Time;

    // The show as opened, with its cue list; nothing to save yet.
    ShowSession(Show show, CueList cues, StageSettings settings, Time now);

    const Show& show() const { return show_; }
    // For the edits that are not rig edits (a slider of the show's exposure or haze, a type added
    // to the show's types before it is patched): call show_changed(now) when one was made.
    Show& edit_show() { return show_; }
    void show_changed(Time now) { show_clock_.changed(now); }

    CueSession& cues() { return cues_; }
    const CueSession& cues() const { return cues_; }
    // The programmer (Stage::set with Source::programmer) and cue playback: the panels' way in.
    Stage& stage() { return step_.stage(); }
    const Stage& stage() const { return step_.stage(); }
    Playback& playback() { return step_.playback(); }
    const History<ShowDocument>& history() const { return history_; }
    const AutosaveClock& show_clock() const { return show_clock_; }

    // The programmer's effects (FrameStep's), at the show clock t.
    void start_effect(Effect effect, double t) { step_.start_effect(std::move(effect), t); }
    bool stop_effect(int number, double t) { return step_.stop_effect(number, t); }
    void stop_effects(double t) { step_.stop_effects(t); }
    const std::vector<RunningEffect>& programmer_effects() const { return step_.programmer_effects(); }

    // The frame at in.time_s: presses, the network's universes, the stage, the heads, the spots.
    Frame frame(const FrameInput& in) { return step_.step(show_, cues_.list(), in); }

    // A planned rig edit (rig_edit.hpp) put into the show; the cue list, the stage and the heads
    // follow the fixtures (values of fixtures gone are dropped). A renumbering autosaves the cue
    // list at once: its file names fixtures by number.
    SessionChange apply(RigEdit edit, Time now);
    // The show's looks (Show::fixture_states, one per rig fixture) replaced, e.g. a manual focus
    // (plan_focus, manual_focus.hpp): the stage and the heads follow; an undo step at the next commit.
    void set_looks(std::vector<FixtureState> looks, Time now);
    // The state before the last edit, or the one the last undo left; an edit still being dragged
    // or typed is committed first, so it is a step of its own. Nothing to undo: no change.
    SessionChange undo(Time now);
    SessionChange redo(Time now);
    // What the show is now becomes the history's current state (call it whenever nothing is being
    // dragged or typed): an edit of the rig, the programmer or the cue list since the last is an
    // undo step.
    void commit(Time now);
    // An MVR imported into a copy of this show (io::import_mvr), put in as one edit: its fixtures
    // added after the rig's, its types, gobos and venue objects. Refused, changing nothing, when
    // the copy's rig does not begin with this rig's fixtures (it is not an import of this show).
    Result<SessionChange> import(Show imported, Time now);
    // An autosave recovered in place of everything: the show and, when given, its cue list (read
    // against the recovered rig); the stage, the heads and the history start over. It has changes
    // then (not saved yet) that the autosave already holds.
    SessionChange recover(Show show, std::optional<CueList> cues, Time now);

    // Record and update (CueSession's) with the programmer's preset references carried into the
    // cue: what the programmer still holds of an applied preset records as the reference. Record
    // takes the programmer's effects too: the new cue starts them, and the programmer lets go of
    // them as it does of its values (playback runs them from the cue); update adds them to the cue.
    Result<std::size_t> record(std::optional<CueNumber> number, const PlaybackState& output, Time now, double t);
    Result<void> update(std::size_t cue, Time now);

    // Groups (group.hpp): edits of the show, undoable (commit) and saved with the show; each is
    // refused as one line, changing nothing. store makes group `number` of `members`, in their
    // order, or gives an existing one these members.
    Result<void> store_group(int number, std::span<const CellRef> members, Time now);
    Result<void> delete_group(int number, Time now);
    Result<void> rename_group(int number, std::string name, Time now);
    // Member `from` of the group moves to `to` (indices into its members): the order fans follow.
    Result<void> move_group_member(int number, std::size_t from, std::size_t to, Time now);

    // Saved cameras (saved_camera.hpp), edits of the show as groups are: `camera` kept under its
    // name (a view of the window: OrbitCamera::camera), or the saved camera `name` deleted.
    Result<void> save_camera(Camera camera, Time now);
    Result<void> delete_saved_camera(const std::string& name, Time now);

    // Presets (preset.hpp), edits of the show as groups are. Every change of a preset changes every
    // cue that refers to it (and the programmer's values taken from it) at once.
    //
    // The programmer takes what preset `number` of `feature` gives each fixture of `selection` (a
    // cell stands for its fixture) and remembers the reference, so that record stores it. Refused
    // when the preset is missing or gives none of them anything.
    Result<void> apply_preset(Feature feature, int number, std::span<const CellRef> selection, Time now);
    // What the programmer holds of `feature` for each fixture of `selection`, stored as preset
    // `number`: per fixture, or with `per_type` per fixture type (the first fixture of each type
    // in the selection's order gives its type's value); merged into an existing preset (its other
    // fixtures and types kept) or, with `merge` false, replacing it. Refused when the programmer
    // holds nothing of the feature for the selection.
    Result<void> store_preset(Feature feature, int number, std::span<const CellRef> selection, Time now,
                              PresetStore how = {});
    // Position preset `number` with points on stage: `points` one per fixture of `selection`, or
    // one for them all; with an empty selection and one point, the point for every fixture.
    // Merged into an existing preset as store_preset is.
    Result<void> store_position_points(int number, std::span<const CellRef> selection,
                                       std::span<const glm::vec3> points, Time now);
    // `preset` in place of the one of its feature and number, or added (check_preset).
    Result<void> set_preset(Preset preset, Time now);
    // A deleted preset's references keep their values, as values, in the cues and the programmer.
    Result<void> delete_preset(Feature feature, int number, Time now);
    Result<void> rename_preset(Feature feature, int number, std::string name, Time now);
    // What the programmer took from presets: per fixture, the references and the values they gave.
    const std::vector<CueFixture>& programmer_presets() const { return applied_presets_; }

    // Saves through `store`; the document is clean then. The message names the file and why.
    Result<void> save_show(SessionStore& store);
    Result<void> save_cues(SessionStore& store);
    // The autosaves due at `now` (the show's and the cue list's clocks), or with `closing` every
    // change an autosave lacks. A failed one is tried again AutosaveClock::kDelay later; the first
    // failure is returned (both are tried).
    Result<void> autosave(SessionStore& store, Time now, bool closing = false);

private:
    SessionChange follow(FixtureMapping previous, const Rig& before, Time now);
    SessionChange step_history(bool undo, Time now);
    bool new_gobos();
    ShowDocument document(Time now) const;
    // Whether `result` succeeded; then the show changed: autosave it.
    Result<void> edited(Result<void> result, Time now);
    // The presets or the rig changed: the cue list's and the programmer's values of presets follow.
    void presets_changed(Time now);

    Show show_;
    CueSession cues_;
    StageSettings settings_;
    FrameStep step_;
    History<ShowDocument> history_;
    AutosaveClock show_clock_;                 // the cue list's is cues_.autosave()
    std::size_t loaded_gobos_;                 // the show's gobos that callers were told of
    std::vector<CueFixture> applied_presets_;  // programmer_presets()
};

}  // namespace previs
