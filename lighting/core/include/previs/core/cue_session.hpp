// A cue list being played and edited, as a console's operator does it in the window: record the
// programmer into a new cue, update a cue with it, delete, renumber, change labels and times, each
// edit noted on the autosave clock (AutosaveClock). The clock is injected: every edit takes the
// time it is made. previs::io saves, autosaves and recovers a session (cue_file.hpp).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "previs/core/autosave_clock.hpp"
#include "previs/core/cue.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/result.hpp"
#include "previs/core/stage.hpp"

namespace previs {

// What of a cue is edited in place, beside its number and its values.
struct CueDetails {
    std::string label;
    Timing timing;
    std::optional<double> follow_s;
    std::array<std::optional<Timing>, 4> group_timing;
    std::vector<int> stop_effects;  // the effects the cue stops

    bool operator==(const CueDetails&) const = default;
};
CueDetails details_of(const Cue& cue);

class CueSession {
public:
    using Time = AutosaveClock::Time;
    static_assert(std::is_same_v<Time, Stage::Time>, "one clock for the stage and the session");

    explicit CueSession(CueList list = {}) : list_(std::move(list)) {}

    const CueList& list() const { return list_; }
    AutosaveClock& autosave() { return autosave_; }
    const AutosaveClock& autosave() const { return autosave_; }

    // What "record" puts into a new cue: what the programmer holds; a cue-only list must hold each
    // cue's whole look, so there also the playback's `output` of this frame, the programmer on top.
    // `presets`: what the programmer took from presets (carry_presets, preset.hpp): the values it
    // still holds of them record as references (here, in record and in update).
    std::vector<CueFixture> recordable(const Stage& stage, const PlaybackState& output, Time now,
                                       std::span<const CueFixture> presets = {}) const;

    // A new cue numbered `number` (nullopt: next_cue_number) recording `recordable`. As on a
    // console the new cue becomes the active one: the programmer is released and playback jumps
    // to the cue at `t` (the show clock), so the stage goes on showing what was recorded. The new
    // cue's index, or "the programmer is empty", "cue 2 exists". Autosaved at once. `effects` (the
    // programmer's, ShowSession::record) are recorded into the cue as the effects it starts.
    Result<std::size_t> record(std::optional<CueNumber> number, Stage& stage, Playback& playback,
                               const PlaybackState& output, Time now, double t,
                               std::span<const CueFixture> presets = {}, std::vector<Effect> effects = {});
    // Merges the programmer into cue `cue` and releases it; "the programmer is empty". `effects` (the
    // programmer's, ShowSession::update) join the effects the cue starts, one of the same number
    // taking the place of the cue's.
    Result<void> update(std::size_t cue, Stage& stage, Time now, std::span<const CueFixture> presets = {},
                        std::span<const Effect> effects = {});
    void remove(std::size_t cue, Time now);
    // Cue `cue`'s new index, or "cue 3 exists".
    Result<std::size_t> renumber(std::size_t cue, CueNumber number, Time now);
    // Edits that wait for the autosave clock: typing is not worth a file each keystroke.
    void set_details(std::size_t cue, CueDetails details, Time now);
    void set_mode(CueMode mode, Time now);
    void set_move_in_black(bool on, Time now);
    // Another list in its place, not saved yet (an autosave recovered).
    void replace(CueList list, Time now);
    // The presets changed (or the rig, which points in position presets depend on): the values of
    // references follow (resolve_presets). The file names the presets, not their values: this is
    // no change to autosave.
    void resolve_presets(const Rig& rig, std::span<const Preset> presets);
    // Preset `number` of `feature` is gone: references to it keep their values, as values.
    void unlink_preset(Feature feature, int number, Time now);
    // The rig changed: previous[i] is the index rig fixture i had before (nullopt: new). Values of
    // fixtures that are gone are dropped (an edit, autosaved at once); the others follow theirs.
    void rig_changed(std::span<const std::optional<std::size_t>> previous, Time now);

private:
    CueList list_;
    AutosaveClock autosave_;
};

}  // namespace previs
