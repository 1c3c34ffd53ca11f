// A show file's groups and presets (docs/show-format.md, "groups" and "presets"): read against the
// show's rig, fixtures named by number, cells as "N.k", fixture types by the show's name for them,
// values as a cue file gives them; written back so that load -> save -> load is exact.
#pragma once

#include <string>
#include <vector>

#include "json_reader.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// "groups": [{"number": 2, "name": "Backs", "members": [101, 102, "301.2"]}, ...]
Result<std::vector<Group>> read_groups(const JsonNode& node, const Rig& rig);
// "presets": [{"feature": "position", "number": 3, "name": "DSC", "fixtures": {"101": {"Pan": 30,
// "Tilt": -20}, "102": {"point": [0, 2, 1]}}, "types": {"spot": {"Tilt": 10}}, "point": [0, 2, 0]}]
// `type_names`: the show's name of each rig type (Show::type_refs).
Result<std::vector<Preset>> read_presets(const JsonNode& node, const Rig& rig, const std::vector<TypeRef>& type_names);

// The show file's lines for them: empty where the show has none, else ",\n  \"groups\": [...]".
std::string groups_json(const std::vector<Group>& groups, const Rig& rig);
std::string presets_json(const std::vector<Preset>& presets, const Rig& rig, const std::vector<TypeRef>& type_names);

}  // namespace previs::io
