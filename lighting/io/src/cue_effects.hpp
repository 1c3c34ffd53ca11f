// A cue's effects in a cue file (docs/cue-format.md, "Effects"): "effects", the effects the cue
// starts, and "stop_effects", the numbers it stops. Every field is checked on the way in and
// written back so that load -> save -> load is exact; a cue without them writes neither.
#pragma once

#include <span>
#include <string>

#include "json_reader.hpp"
#include "previs/core/cue.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/rig.hpp"

namespace previs::io {

// Reads the cue object `node`'s "effects" and "stop_effects" (both optional) into `cue`; an effect
// around a position preset the show's `presets` lack is refused.
Result<void> read_cue_effects(const JsonNode& node, const Rig& rig, std::span<const Preset> presets, Cue& cue);

// The cue's effect fields as the cue file writes them, each on a line of its own after the cue's
// fixtures (",\n     \"effects\": [...]"), or "" when it has none.
std::string cue_effects_json(const Cue& cue, const Rig& rig);

}  // namespace previs::io
