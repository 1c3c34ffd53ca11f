// What undo and redo restore: everything a designer edits besides the view and the venue: the
// rig with its looks and type names, the groups and presets, the saved cameras, the cue list and
// the programmer.
// (Gobo images are not in it: adding a type only ever adds images, and an image no type names
// does no harm.)
#pragma once

#include <span>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"

namespace previs {

struct ShowDocument {
    Rig rig;
    std::vector<FixtureState> looks;  // Show::fixture_states
    std::vector<TypeRef> type_refs;
    CueList cues;
    std::vector<CueFixture> programmer;  // what it holds; the values of other params are defaults
    std::vector<Group> groups{};         // Show::groups
    std::vector<Preset> presets{};       // Show::presets
    std::vector<Camera> cameras{};       // Show::saved_cameras

    bool operator==(const ShowDocument&) const = default;
};

ShowDocument capture(const Show& show, const CueList& cues, const Stage& stage, Stage::Time now);

// Puts the document's rig, looks, type names, groups, presets, saved cameras and cue list into `show` and `cues`. Returns where
// the fixtures it brings back were (match_fixtures), for the stage; the stage's programmer is
// then set with hold_programmer.
FixtureMapping restore(const ShowDocument& document, Show& show, CueList& cues);

// The programmer holds exactly `held` (as capture took it) and nothing else.
void hold_programmer(Stage& stage, std::span<const CueFixture> held, Stage::Time now);

}  // namespace previs
