// A fixture type as its data sheet and DMX chart describe it (modelled on GDTF): physical ranges,
// optics, wheels, and DMX modes whose channels map DMX ranges to physical values or wheel slots.
// Built-in types are files under lighting/profiles/, read by previs::io.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/fixture_model.hpp"
#include "previs/core/gobo.hpp"
#include "previs/core/result.hpp"

namespace previs {

// GDTF attribute names, so that importers map onto this model without renaming. Haze1 and Fan1
// are GDTF's Haze(n) and Fan(n) ("fog or hazer's haze / fan feature", Annex A) of the first
// generator.
enum class Attribute {
    Pan,
    Tilt,
    Dimmer,
    Zoom,
    Focus1,
    Iris,
    Frost1,
    Prism1,
    Prism1PosRotate,
    Gobo1,
    Gobo1PosRotate,
    Gobo2,
    Gobo2PosRotate,
    Color1,
    ColorAdd_R,
    ColorAdd_G,
    ColorAdd_B,
    ColorAdd_W,
    ColorSub_C,
    ColorSub_M,
    ColorSub_Y,
    CTO,
    Shutter1,
    Haze1,
    Fan1,
};
std::string_view attribute_name(Attribute a);
std::optional<Attribute> parse_attribute(std::string_view name);
// The attributes a cell has of its own (CellState): its level and its colour's mixing. A channel
// of any other attribute drives the whole fixture.
bool cell_attribute(Attribute a);

// What a DMX range of a channel does.
enum class RangeKind {
    linear,  // physical value from `from` at dmx_from to `to` at dmx_to
    slot,    // selects wheel slot `slot` (gobo, colour, prism: 0 = open)
    spin,    // continuous rotation, `from`..`to` in rpm (negative = counter-clockwise)
    shake,   // wheel slot `slot` shaking, `from`..`to` in Hz
    open,    // shutter open
    closed,  // shutter closed
    strobe,  // shutter strobing, `from`..`to` in Hz
};

struct DmxRange {
    std::uint32_t dmx_from = 0;  // inclusive, in the channel's resolution (8 or 16 bit)
    std::uint32_t dmx_to = 255;  // inclusive
    RangeKind kind = RangeKind::linear;
    float from = 0.0f;
    float to = 1.0f;
    int slot = 0;

    bool operator==(const DmxRange&) const = default;
};

struct DmxChannel {
    Attribute attribute = Attribute::Dimmer;
    int coarse = 0;           // offset from the start address, from 0
    std::optional<int> fine;  // 16-bit: value = coarse * 256 + fine
    std::uint32_t default_value = 0;
    std::vector<DmxRange> ranges;  // sorted, not overlapping
    // The cell it drives (an index into FixtureType::cells), for a cell_attribute: a pixel's dimmer
    // or colour. None: the whole fixture (a master dimmer multiplies every cell's level).
    std::optional<int> cell{};

    std::uint32_t max_value() const { return fine ? 65535u : 255u; }

    bool operator==(const DmxChannel&) const = default;
};

struct DmxMode {
    std::string name;
    int footprint = 0;  // slots used: 1 + the highest offset
    std::vector<DmxChannel> channels;

    bool operator==(const DmxMode&) const = default;
};

struct WheelSlot {
    std::string name;
    std::string gobo;           // gobo wheels: image name (gobos/NAME.png); "" = open
    glm::vec3 color{1.0f};      // colour wheels: linear filter colour
    int facets = 0;             // prism wheels: number of facets, 0 = no prism
    bool linear_prism = false;  // facets in a row instead of a circle

    bool operator==(const WheelSlot&) const = default;
};

struct Wheel {
    std::string name;
    std::vector<WheelSlot> slots;  // slot 0 is open

    bool operator==(const Wheel&) const = default;
};

enum class DimmerCurve { linear, square, s_curve };

// Type files before field angles gave an edge softness, 0.15 unless said (a profile's sharp lens);
// a type's field angle over its beam angle when its file gives none is what that default maps
// onto (photometry.hpp, field_from_edge_softness).
inline constexpr float kLegacyEdgeSoftness = 0.15f;
inline constexpr float kDefaultFieldToBeam = 1.0f / (1.0f - 0.5f * kLegacyEdgeSoftness);

// The yoke of a light whose type has no Pan and Tilt channels and whose file gives no travel (a
// QLC+ PAR: Focus Type="Fixed" PanMax="0"): it is focused by hand within this travel, the built-in
// par's and fixed_profile's (manual_focus.hpp).
inline constexpr float kHandFocusPanRangeDeg = 360.0f;
inline constexpr float kHandFocusTiltRangeDeg = 270.0f;

// One light of a fixture of several (a pixel bar's LED, a cluster's lens, a QLC+ head): where it
// sits and where it points in the head's frame (the frame pan and tilt turn; for a type without
// its own model, the lens's), its beam leaving along its own -Z, and its part of the type's flux.
// The cells share the type's optics; their channels (DmxChannel::cell) give each its dimmer and
// colour.
struct FixtureCell {
    std::string name;
    glm::vec3 position{0.0f};     // metres, in the head's frame
    glm::mat3 orientation{1.0f};  // the cell's axes in the head's frame (rigid)
    float flux_share = 1.0f;      // part of FixtureType::luminous_flux_lm; the cells' shares sum to 1

    bool operator==(const FixtureCell&) const = default;
};

struct FixtureType {
    std::string manufacturer;
    std::string name;

    // Physical data.
    float pan_range_deg = 540.0f;   // centred on 0: -270..270
    float tilt_range_deg = 270.0f;  // centred on 0
    float zoom_min_deg = 8.0f;      // beam angle (full angle at 50 % of the peak) range
    float zoom_max_deg = 36.0f;
    // The field angle (full angle at 10 % of the peak) over the beam angle at zoom_min_deg and at
    // zoom_max_deg; between, linear in the beam angle (photometry.hpp, zoom_angles).
    float field_to_beam_narrow = kDefaultFieldToBeam;
    float field_to_beam_wide = kDefaultFieldToBeam;
    float pan_speed_deg_s = 240.0f;
    float tilt_speed_deg_s = 200.0f;
    float luminous_flux_lm = 20000.0f;
    glm::vec3 body_size{0.4f, 0.3f, 0.6f};  // base width, depth, total height, metres
    SharedFixtureModel model;               // its own body (GDTF models); none: the simple one
    // A hazer's: the haze percent (Atmosphere::haze_percent) it holds a venue at with its output
    // and fan at full (frame_atmosphere). 0 for every light.
    float haze_percent = 0.0f;

    // Optics.
    bool cmy = false;
    bool rgb = false;
    float cto_kelvin_min = 3200.0f;  // full CTO
    DimmerCurve dimmer_curve = DimmerCurve::square;
    std::optional<Wheel> color_wheel;
    std::vector<Wheel> gobo_wheels;  // at most two; which rotate is in their channels
    std::optional<Wheel> prism_wheel;

    std::vector<DmxMode> modes;
    // Its lights, each one spot (cell_spots, fixture_spot.hpp). None: one light at the lens along
    // the head's -Z, the whole flux (every single-beam type).
    std::vector<FixtureCell> cells{};

    // Gobo images that the type's own file holds (a GDTF archive's wheels/), under the names its
    // wheel slots give them; a show takes them from here instead of from a file.
    SharedGobos gobo_images;
    // What the file it was read from (GDTF, QLC+) describes that this model cannot hold: one
    // line per kind of loss, for the designer to read. Empty for previs's own type files.
    std::vector<std::string> import_losses;

    const DmxMode* find_mode(std::string_view name) const;
    // The spots a fixture of this type makes: one a cell, at least one.
    std::size_t cell_count() const { return cells.empty() ? 1 : cells.size(); }
    const Gobo* find_gobo_image(const std::string& name) const { return gobo_images.find(name); }

    bool operator==(const FixtureType&) const = default;
};

// Refuses a type whose manufacturer, name, mode, wheel, slot or gobo names pass kMaxNameBytes
// (text.hpp): what GDTF and QLC+ readers check of the type they built.
Result<void> check_names(const FixtureType& type);

}  // namespace previs
