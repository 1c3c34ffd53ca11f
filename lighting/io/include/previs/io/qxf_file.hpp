// QLC+ fixture definitions (.qxf, as Debian's qlcplus-data installs about 1,350 of them) read into
// a FixtureType: channels by their presets and groups, capabilities as DMX ranges, gobo images and
// wheel colours, modes, physical data. What the model cannot hold is listed in
// FixtureType::import_losses. The mapping is documented in docs/exchange-formats.md.
#pragma once

#include <filesystem>
#include <string>

#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// QLC+'s data folder (fixtures/ and gobos/): $PREVIS_QLCPLUS_DIR when set, else
// /usr/share/qlcplus. It need not exist.
std::filesystem::path qlcplus_dir();

// Reads a .qxf. Gobo images (QLC+ names them relative to its gobo folder) are looked for in the
// "gobos" folder beside the file, then in qlcplus_dir()/gobos; a slot holds its image's absolute
// path. A file that cannot be used at all is one line naming the file and the element:
// "X.qxf: FixtureDefinition: no <Mode>".
Result<FixtureType> load_qxf_fixture_type(const std::filesystem::path& file);

// What a fixture library lists of a .qxf, read cheaply from the start of the file (its
// <Manufacturer>, <Model> and <Type> elements) without parsing the rest. Empty fields where the
// start lacks them.
struct QxfHeader {
    std::string manufacturer;
    std::string model;
    std::string type;  // QLC+'s kind: "Moving Head", "Scanner", "Color Changer", ...
};
QxfHeader read_qxf_header(const std::filesystem::path& file);

}  // namespace previs::io
