// What previs makes of a fixture type, as text lines for a person: `previs fixture` prints a
// type's description, and the headless commands print each imported type's import losses once.
#pragma once

#include <string>
#include <vector>

#include "previs/core/fixture_type.hpp"

namespace previs {

struct Show;

// A type as previs models it: names, the beam (zoom, edge and flux, or none), pan and tilt, colour mixing,
// each wheel and its slots, the modes, and for `mode` (nullptr: every mode) each channel with
// its slots, default and what each DMX range drives, then the import losses. Lines end without
// a newline; a channel's ranges are indented under it.
std::vector<std::string> describe_type(const FixtureType& type, const DmxMode* mode = nullptr);

// One line for each of the show's types whose import lost something (FixtureType::import_losses):
// `type "NAME" (FILE): FIRST LOSS` and how many more there are; with `verbose`, the type's line
// and then every loss under it. Nothing for types that lost nothing (previs's own).
std::vector<std::string> import_loss_report(const Show& show, bool verbose);

}  // namespace previs
