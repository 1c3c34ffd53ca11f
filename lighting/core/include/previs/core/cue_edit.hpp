// Editing a cue list as a console does: record the programmer into a new cue (a tracking list
// keeps only what changes), update a cue with it, renumber, delete.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/stage.hpp"

namespace previs {

// What `source` holds of each fixture, as cue values (fixtures holding nothing are left out).
std::vector<CueFixture> held_values(const Stage& stage, Source source, Stage::Time now);

// The number a new cue gets when none is given: the next whole number after the last cue.
CueNumber next_cue_number(const CueList& list);

// Inserts a cue numbered `number` recording `values`. In a tracking list only the values that
// differ from the look the list already has at that point are recorded (what tracks in from the
// cues before needs no recording). The index of the new cue, or "cue 2 exists".
Result<std::size_t> record_cue(CueList& list, CueNumber number, std::span<const CueFixture> values,
                               std::span<const FixtureState> base);

// Merges `values` into cue `cue`: recorded parameters take the new values, others are added. A
// feature the values give takes their preset reference or none (CueFixture::presets); a tracking
// record keeps a referenced feature's values even where they track in.
void update_cue(CueList& list, std::size_t cue, std::span<const CueFixture> values);

// Gives cue `cue` a new number, keeping the list in order; the cue's new index, or "cue 3 exists".
Result<std::size_t> renumber_cue(CueList& list, std::size_t cue, CueNumber number);

// The rig changed: previous[i] is the index rig fixture i had before (nullopt: a new fixture).
// Values per fixture (a cue's, the programmer's as capture takes them) follow their fixtures, in
// fixture order; those of fixtures no longer in the rig are dropped. Whether any was dropped.
bool remap_cue_fixtures(std::vector<CueFixture>& fixtures, std::span<const std::optional<std::size_t>> previous);
// The same for every cue of the list, its effects' members too (the cue file, written by fixture
// number, changes only when a value or a member is dropped).
bool remap_cue_fixtures(CueList& list, std::span<const std::optional<std::size_t>> previous);

}  // namespace previs
