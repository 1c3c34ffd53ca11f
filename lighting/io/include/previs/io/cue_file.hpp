// Cue files (JSON, versioned): a show's cue list with its timings and, per cue, the values it
// records for each fixture of the rig, by fixture number. Saved atomically, with an autosave beside
// the file for recovery. The format is documented in docs/cue-format.md.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "previs/core/cue.hpp"
#include "previs/core/cue_session.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"
#include "previs/io/autosave.hpp"

namespace previs::io {

inline constexpr int kCueFileVersion = 1;

// Reads a cue list for `rig`: fixture numbers, attributes and their ranges are checked against
// it, and references to presets against `presets` (the show's), whose values they take
// (resolve_presets). Errors name the file, the JSON path and the value, e.g.
// "cues.json: cues[2].fixtures.999: no fixture 999 in the rig",
// "cues.json: cues[0].fixtures.101.presets.position: no position preset 3 in the show".
Result<CueList> load_cues(const std::filesystem::path& file, const Rig& rig, std::span<const Preset> presets = {});

// The file's text: a feature a fixture takes from a preset as the reference alone. Precondition: every CueFixture::fixture indexes rig.fixtures.
std::string cues_to_json(const CueList& list, const Rig& rig);

// Writes cues_to_json atomically: a failed save leaves the previous file intact.
Result<void> save_cues(const std::filesystem::path& file, const CueList& list, const Rig& rig);

// Writes the autosave (autosave.hpp: FILE.autosave) atomically; a newer one is recovered with
// load_cues(autosave_path(file), rig).
Result<void> autosave_cues(const std::filesystem::path& file, const CueList& list, const Rig& rig);

// The autosave `recovery` (as newer_autosave finds it) in the session's place, not saved yet.
Result<void> recover_session(CueSession& session, const std::filesystem::path& recovery, const Rig& rig,
                             CueSession::Time now, std::span<const Preset> presets = {});

}  // namespace previs::io
