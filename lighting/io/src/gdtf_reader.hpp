// The parts of the GDTF reader (gdtf_file.cpp reads the archive, the wheels and the geometry;
// gdtf_modes.cpp the DMX modes), and what they pass between them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gdtf_common.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"
#include "xml_reader.hpp"

namespace previs::io::gdtf {

// The previs wheel a GDTF wheel became, by the attribute whose channel selects it.
enum class WheelRole { color, gobo1, gobo2, prism };

// How a GDTF wheel's slots (numbered from 1) became previs's (0 is open): a first slot that is
// open is previs's slot 0, else previs's open slot 0 is added before the GDTF slots.
struct WheelNumbering {
    int gdtf_slots = 0;
    int offset = 0;  // GDTF number - previs slot
};

// Where a cell of the type (FixtureType::cells, one a Beam instance) sits in the geometry tree, so
// that the modes' channels can be given to it.
struct CellGeometry {
    std::vector<std::string> path;  // the geometries from the Beam up to the top, as instanced
    // Through a GeometryReference: the referenced geometry's name, the names inside it, and the
    // reference's DMX offsets by DMX break (its <Break>s).
    std::string referenced;
    std::vector<std::string> referenced_names;
    std::map<int, int> breaks;
};

// A mode's channel given to a cell, with the DMX offset its instance adds (a GeometryReference's
// Break); cell none: the whole fixture.
struct CellChannel {
    std::optional<int> cell;
    int shift = 0;
};

struct ReadContext {
    const XmlFile& xml;
    FixtureType& type;
    Losses& losses;
    std::map<std::string, WheelRole> wheels;          // GDTF wheel name -> what it became
    std::map<std::string, WheelNumbering> numbering;  // GDTF wheel name -> its slots' numbers
    // The travel of virtual Pan and Tilt channels (no DMX offset): a fixture focused by hand.
    std::map<Attribute, glm::vec2> virtual_travel;
    std::vector<CellGeometry> cells;  // as type.cells; empty for a type of one beam
};

// The cells a channel of `geometry` on DMX break `dmx_break` drives: one instance a cell where it
// names a referenced geometry (or one inside it), the one cell whose path it lies on where only
// one has it; else (a geometry every cell shares, the base) the whole fixture.
std::vector<CellChannel> channel_cells(const ReadContext& c, const std::string& geometry, int dmx_break);

// The previs attribute a GDTF logical channel drives, or nullopt where previs has none.
std::optional<Attribute> channel_attribute(std::string_view gdtf_attribute);

// The wheel each wheel attribute's channel functions name (Color1 -> its colour wheel, ...),
// first named first.
std::map<std::string, WheelRole> wheel_roles(const pugi::xml_node& fixture_type);

// A Beam geometry's photometry into the type: BeamAngle and FieldAngle (GDTF's 50 % and 10 %
// angles) as a fixed beam (a Zoom channel's physical range widens it later, read_modes), and the
// LuminousFlux. A missing BeamAngle is a sharp lens's (kDefaultFieldToBeam), 0 a wash's.
Result<void> read_beam_photometry(ReadContext& context, const pugi::xml_node& beam);

// Reads the fixture type's <DMXModes> into type.modes, with the physical ranges the channels give (pan and tilt
// travel, zoom range, CTO) into the type.
Result<void> read_modes(ReadContext& context, const pugi::xml_node& fixture_type);

}  // namespace previs::io::gdtf
