// One fixture's attribute values as cue files write them ({"Pan": 30, "Color": {"wheel": 2}},
// docs/cue-format.md), shared by the cue file and the show file's presets, so that both spell and
// bound them alike.
#pragma once

#include <string>

#include "json_reader.hpp"
#include "json_writer.hpp"
#include "previs/core/param.hpp"

namespace previs::io {

// Parameter `p`'s value at `node` into `s`, within `type`'s ranges and wheels; messages name the
// value's `owner` ("fixture 101", "fixture type \"spot\""). Not Cells (cells have entries of their
// own in cue files).
Result<void> read_attribute(Param p, const JsonNode& node, std::string owner, const FixtureType& type, FixtureState& s);
// The value as read_attribute reads it back.
Ordered attribute_json(Param p, const FixtureState& s, const FixtureType& type);

}  // namespace previs::io
