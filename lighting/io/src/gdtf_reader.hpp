// The parts of the GDTF reader (gdtf_file.cpp reads the archive, the wheels and the geometry;
// gdtf_modes.cpp the DMX modes), and what they pass between them.
#pragma once

#include <map>
#include <optional>
#include <string>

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

struct ReadContext {
    const XmlFile& xml;
    FixtureType& type;
    Losses& losses;
    std::map<std::string, WheelRole> wheels;          // GDTF wheel name -> what it became
    std::map<std::string, WheelNumbering> numbering;  // GDTF wheel name -> its slots' numbers
    // The travel of virtual Pan and Tilt channels (no DMX offset): a fixture focused by hand.
    std::map<Attribute, glm::vec2> virtual_travel;
};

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
