// GDTF fixture types (DIN SPEC 15800: a zip of description.xml, wheels/ and models/) read into the
// project's FixtureType: the geometry tree (axes, beam), DMX modes, wheels with their gobo images,
// the models as the type's body. What the model cannot hold is listed in import_losses; a file
// that cannot be used is one line naming the file and the XML element. The mapping is documented
// in docs/exchange-formats.md.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// A .gdtf file, or one inside an MVR archive named as a path through it
// ("scene.mvr/Robe@Robin_Viva_CMY.gdtf": the archive is a file, the rest an entry in it).
Result<FixtureType> load_gdtf_type(const std::filesystem::path& file);

// A GDTF's bytes; `label` names it in messages ("scene.mvr/Robe@Robin_Viva_CMY.gdtf").
Result<FixtureType> read_gdtf_type(std::string bytes, const std::string& label);

// A GDTF of `type` (its description.xml and its gobo images under wheels/, taken from `gobos` by
// the names its wheel slots give: a show's gobos), for an MVR export of a type that did not come
// from a GDTF: read back by read_gdtf_type, it gives the same type (names, physical data, wheels,
// modes).
Result<std::string> gdtf_bytes(const FixtureType& type, std::span<const Gobo> gobos, const std::string& label);

}  // namespace previs::io
