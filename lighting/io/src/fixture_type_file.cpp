#include "previs/io/fixture_type_file.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "inside_folder.hpp"
#include "json_reader.hpp"
#include "previs/core/atmosphere.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/param.hpp"
#include "previs/core/photometry.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/qxf_file.hpp"

namespace previs::io {

std::filesystem::path builtin_profile_dir() {
    if (const char* dir = std::getenv("PREVIS_DATA_DIR")) return std::filesystem::path(dir) / "lighting" / "profiles";
    return std::filesystem::path(PREVIS_DATA_DIR) / "lighting" / "profiles";
}

namespace {

bool has_extension(const std::filesystem::path& file, std::string_view extension) {
    std::string e = file.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == extension;
}

std::unexpected<Error> fail_at(const JsonNode& node, const std::string& what) {
    return std::unexpected(node.error(what));
}

// "a, b or c"
std::string join_or(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
        out += words[i];
    }
    return out;
}

Result<bool> as_bool(const JsonNode& node) {
    if (!node.value().is_boolean()) return fail_at(node, "expected true or false, got " + describe(node.value()));
    return node.value().get<bool>();
}

Result<bool> boolean(const JsonNode& node, const char* key, bool fallback) {
    if (!node.has(key)) return fallback;
    return as_bool(node.child(key));
}

// ---------------------------------------------------------------------------------------------
// Attributes and range kinds

// fixture_type.cpp static_asserts that Fan1 is the last attribute.
constexpr int kAttributeCount = static_cast<int>(Attribute::Fan1) + 1;

std::string attribute_list() {
    std::string out;
    for (int i = 0; i < kAttributeCount; ++i) {
        if (i > 0) out += ", ";
        out += attribute_name(static_cast<Attribute>(i));
    }
    return out;
}

constexpr std::array<std::pair<RangeKind, std::string_view>, 7> kRangeKinds{{
    {RangeKind::linear, "linear"},
    {RangeKind::slot, "slot"},
    {RangeKind::spin, "spin"},
    {RangeKind::shake, "shake"},
    {RangeKind::open, "open"},
    {RangeKind::closed, "closed"},
    {RangeKind::strobe, "strobe"},
}};

std::string kind_name(RangeKind kind) {
    for (const auto& [k, name] : kRangeKinds)
        if (k == kind) return std::string(name);
    return "?";
}

std::optional<RangeKind> parse_kind(std::string_view name) {
    for (const auto& [k, spelled] : kRangeKinds)
        if (spelled == name) return k;
    return std::nullopt;
}

// The range kinds a channel of `a` can have: the ones decode() gives a meaning to, plus a
// colour wheel's spin, which data sheets list.
std::vector<RangeKind> kinds_for(Attribute a) {
    using enum RangeKind;
    switch (a) {
        case Attribute::Gobo1:
        case Attribute::Gobo2: return {slot, shake, spin};
        case Attribute::Color1: return {slot, spin};
        case Attribute::Prism1: return {slot};
        case Attribute::Gobo1PosRotate:
        case Attribute::Gobo2PosRotate:
        case Attribute::Prism1PosRotate: return {linear, spin};
        case Attribute::Shutter1: return {open, closed, strobe};
        default: return {linear};
    }
}

// The physical span of a linear range that gives none; nullopt where the attribute has no
// linear meaning (wheel selections, the shutter), so its channel must list its ranges.
std::optional<glm::vec2> default_physical(Attribute a, const FixtureType& type) {
    switch (a) {
        case Attribute::Pan: return glm::vec2(-0.5f, 0.5f) * type.pan_range_deg;
        case Attribute::Tilt: return glm::vec2(-0.5f, 0.5f) * type.tilt_range_deg;
        case Attribute::Zoom: return glm::vec2(type.zoom_min_deg, type.zoom_max_deg);
        case Attribute::Gobo1PosRotate:
        case Attribute::Gobo2PosRotate:
        case Attribute::Prism1PosRotate: return glm::vec2(0.0f, 360.0f);
        case Attribute::Dimmer:
        case Attribute::Focus1:
        case Attribute::Iris:
        case Attribute::Frost1:
        case Attribute::ColorAdd_R:
        case Attribute::ColorAdd_G:
        case Attribute::ColorAdd_B:
        case Attribute::ColorAdd_W:
        case Attribute::ColorSub_C:
        case Attribute::ColorSub_M:
        case Attribute::ColorSub_Y:
        case Attribute::CTO:
        case Attribute::Haze1:
        case Attribute::Fan1: return glm::vec2(0.0f, 1.0f);
        default: return std::nullopt;
    }
}

// The wheel an attribute drives, with its place in the file for messages; nullopt for
// attributes that drive none. `wheel` is null where the type lacks that wheel.
struct WheelRef {
    const Wheel* wheel;
    std::string where;
};

std::optional<WheelRef> wheel_of(Attribute a, const FixtureType& type) {
    const TypeWheel w = attribute_wheel(a);
    const Wheel* wheel = type_wheel(type, w);
    switch (w) {
        case TypeWheel::none: return std::nullopt;
        case TypeWheel::color: return WheelRef{wheel, "color.wheel"};
        case TypeWheel::gobo1: return WheelRef{wheel, "gobo_wheels[0]"};
        case TypeWheel::gobo2: return WheelRef{wheel, "gobo_wheels[1]"};
        case TypeWheel::prism: return WheelRef{wheel, "prism_wheel"};
    }
    return std::nullopt;
}

// What a range's `physical` values may be: the type's own travel for Pan, Tilt and Zoom (so that a
// decoded state stays within what a look or a cue accepts), degrees for the indexed rotations,
// rpm for spins, Hz for shake and strobe, levels 0..1 for the rest.
Range physical_range(Attribute a, RangeKind kind, const FixtureType& type) {
    if (kind == RangeKind::spin) return kSpins;
    if (kind == RangeKind::shake || kind == RangeKind::strobe) return kRates;
    switch (a) {
        case Attribute::Pan: return Range::closed(-0.5f * type.pan_range_deg, 0.5f * type.pan_range_deg);
        case Attribute::Tilt: return Range::closed(-0.5f * type.tilt_range_deg, 0.5f * type.tilt_range_deg);
        case Attribute::Zoom: return Range::closed(type.zoom_min_deg, type.zoom_max_deg);
        case Attribute::Gobo1PosRotate:
        case Attribute::Gobo2PosRotate:
        case Attribute::Prism1PosRotate: return kAngles;
        default: return kLevels;
    }
}

bool is_cmy(Attribute a) {
    return a == Attribute::ColorSub_C || a == Attribute::ColorSub_M || a == Attribute::ColorSub_Y;
}
bool is_rgb(Attribute a) {
    return a == Attribute::ColorAdd_R || a == Attribute::ColorAdd_G || a == Attribute::ColorAdd_B ||
           a == Attribute::ColorAdd_W;
}
bool is_hazer(Attribute a) { return a == Attribute::Haze1 || a == Attribute::Fan1; }

// ---------------------------------------------------------------------------------------------
// Physical data, colour system, wheels

// The field angles at the zoom's ends: `field` as given, else the legacy `edge_softness`'s mapping
// (photometry.hpp, field_from_edge_softness; 0.15 when neither is there).
Result<glm::vec2> read_field(const JsonNode& node, glm::vec2 zoom) {
    if (node.has("field") && node.has("edge_softness"))
        return fail_at(node.child("edge_softness"), "give \"field\" or the older \"edge_softness\", not both");
    if (!node.has("field")) {
        PREVIS_TRY(edge, node.number("edge_softness", kLegacyEdgeSoftness, kLevels));
        return glm::vec2(field_from_edge_softness(zoom.x, edge), field_from_edge_softness(zoom.y, edge));
    }
    PREVIS_TRY(field, node.child("field").as_vec2(Range::open(0, 180)));
    const auto ratio_ok = [](float f, float b) { return f >= b * kMinFieldToBeam && f <= b * kMaxFieldToBeam; };
    if (!ratio_ok(field.x, zoom.x) || !ratio_ok(field.y, zoom.y))
        return fail_at(node.child("field"), "expected field angles " + format_number(kMinFieldToBeam) + " to " +
                                                format_number(kMaxFieldToBeam) + " times the zoom's beam angles [" +
                                                format_number(zoom.x) + ", " + format_number(zoom.y) + "], got [" +
                                                format_number(field.x) + ", " + format_number(field.y) + "]");
    return field;
}

Result<void> read_physical(const JsonNode& node, FixtureType& type) {
    PREVIS_CHECK(node.expect_object({"pan_range", "tilt_range", "zoom", "field", "pan_speed", "tilt_speed",
                                     "luminous_flux", "edge_softness", "body", "haze"}));
    PREVIS_TRY(pan, node.number("pan_range", type.pan_range_deg, Range::closed(0, 720)));
    PREVIS_TRY(tilt, node.number("tilt_range", type.tilt_range_deg, Range::closed(0, 360)));
    glm::vec2 zoom{type.zoom_min_deg, type.zoom_max_deg};
    if (node.has("zoom")) {
        PREVIS_TRY(z, node.child("zoom").as_vec2(Range::open(0, 180)));
        if (z.x > z.y)
            return fail_at(node.child("zoom"), "expected [min, max] beam angles with 0 < min <= max < 180, got [" +
                                                   format_number(z.x) + ", " + format_number(z.y) + "]");
        zoom = z;
    }
    PREVIS_TRY(field, read_field(node, zoom));
    PREVIS_TRY(pan_speed, node.number("pan_speed", type.pan_speed_deg_s, Range::open(0, 1e4f)));
    PREVIS_TRY(tilt_speed, node.number("tilt_speed", type.tilt_speed_deg_s, Range::open(0, 1e4f)));
    // 0: a fixture that throws no light (a hazer).
    PREVIS_TRY(flux, node.number("luminous_flux", type.luminous_flux_lm, Range::closed(0, 1e7f)));
    PREVIS_TRY(body, node.vec3("body", type.body_size, Range::above(0, 10)));
    PREVIS_TRY(haze, node.number("haze", type.haze_percent, Range::closed(0, kMaxHazePercent)));
    type.pan_range_deg = pan;
    type.tilt_range_deg = tilt;
    type.zoom_min_deg = zoom.x;
    type.zoom_max_deg = zoom.y;
    type.field_to_beam_narrow = field.x / zoom.x;
    type.field_to_beam_wide = field.y / zoom.y;
    type.pan_speed_deg_s = pan_speed;
    type.tilt_speed_deg_s = tilt_speed;
    type.luminous_flux_lm = flux;
    type.body_size = body;
    type.haze_percent = haze;
    return {};
}

enum class WheelKind { color, gobo, prism };

// Where a gobo slot's image is: a bare name in the gobo folder, a path beside the type file.
struct GoboFolders {
    std::filesystem::path gobo_dir;
    std::filesystem::path type_dir;
};

Result<WheelSlot> read_wheel_slot(const JsonNode& node, WheelKind kind, const GoboFolders& folders) {
    WheelSlot slot;
    switch (kind) {
        case WheelKind::color: {
            PREVIS_CHECK(node.expect_object({"name", "color"}));
            if (!node.has("color")) return fail_at(node, "missing field \"color\"");
            PREVIS_TRY(color, node.child("color").as_vec3(kLevels));
            slot.color = color;
            break;
        }
        case WheelKind::gobo: {
            PREVIS_CHECK(node.expect_object({"name", "gobo"}));
            PREVIS_TRY(gobo, node.non_empty_string("gobo", kMaxNameBytes));
            const bool builtin = !is_gobo_path(gobo);
            // A type's own image is in its folder (or below): a type file from elsewhere cannot
            // make the show read a file beside it.
            std::filesystem::path image = gobo_file(gobo, folders.gobo_dir);
            if (!builtin) {
                const auto own = resolve_inside(folders.type_dir, gobo, "the type file's folder");
                if (!own) return fail_at(node.child("gobo"), own.error());
                image = *own;
            }
            // A built-in image must be one; the show that loads a type's own image says what
            // is wrong with it (load_gobo_image), so here it need only be there.
            std::error_code ec;
            if (builtin ? !std::filesystem::is_regular_file(image, ec) : !std::filesystem::exists(image, ec))
                return fail_at(node.child("gobo"),
                               "unknown gobo " + in_quotes(gobo) + " (no file " + path_text(image) + ")");
            // A type's own image is named by its file, so that two types' images never share
            // a name.
            slot.gobo = builtin ? gobo : image.lexically_normal().string();
            break;
        }
        case WheelKind::prism: {
            PREVIS_CHECK(node.expect_object({"name", "facets", "layout"}));
            if (!node.has("facets")) return fail_at(node, "missing field \"facets\"");
            PREVIS_TRY(facets, node.child("facets").as_int(2, 64));
            slot.facets = facets;
            if (node.has("layout")) {
                PREVIS_TRY(layout, node.string("layout"));
                if (layout != "circular" && layout != "linear")
                    return fail_at(node.child("layout"),
                                   "unknown prism layout " + in_quotes(layout) + " (circular or linear)");
                slot.linear_prism = layout == "linear";
            }
            break;
        }
    }
    PREVIS_TRY(name, node.non_empty_string("name", kMaxNameBytes));
    slot.name = name;
    return slot;
}

// Slot 0, the open hole, is implicit: the file lists slots 1..n.
Result<Wheel> read_wheel(const JsonNode& node, WheelKind kind, std::string name, const GoboFolders& folders) {
    PREVIS_CHECK(node.expect_object({"name", "slots"}));
    Wheel wheel;
    wheel.name = std::move(name);
    if (node.has("name")) {
        PREVIS_TRY(given, node.non_empty_string("name", kMaxNameBytes));
        wheel.name = given;
    }
    WheelSlot open;
    open.name = "Open";
    wheel.slots.push_back(open);
    if (!node.has("slots")) return fail_at(node, "missing field \"slots\"");
    const JsonNode slots = node.child("slots");
    PREVIS_CHECK(slots.expect_array());
    if (slots.value().empty()) return fail_at(slots, "a wheel needs at least one slot besides the open one");
    for (std::size_t i = 0; i < slots.value().size(); ++i) {
        PREVIS_TRY(slot, read_wheel_slot(slots.element(i), kind, folders));
        wheel.slots.push_back(std::move(slot));
    }
    return wheel;
}

Result<void> read_color(const JsonNode& node, FixtureType& type, const GoboFolders& folders) {
    PREVIS_CHECK(node.expect_object({"cmy", "rgb", "cto_kelvin", "wheel"}));
    PREVIS_TRY(cmy, boolean(node, "cmy", type.cmy));
    PREVIS_TRY(rgb, boolean(node, "rgb", type.rgb));
    PREVIS_TRY(cto, node.number("cto_kelvin", type.cto_kelvin_min, Range::closed(1000, 10000)));
    if (node.has("wheel")) {
        PREVIS_TRY(wheel, read_wheel(node.child("wheel"), WheelKind::color, "Color", folders));
        type.color_wheel = std::move(wheel);
    }
    type.cmy = cmy;
    type.rgb = rgb;
    type.cto_kelvin_min = cto;
    return {};
}

// ---------------------------------------------------------------------------------------------
// DMX modes

// One line of a mode's DMX chart, as read in the first pass.
struct Entry {
    JsonNode node;
    std::size_t index = 0;
    int slot = 0;
    std::optional<Attribute> attribute;  // none: an unmodelled slot
    bool fine = false;
    std::string unmodelled;

    std::string label() const {
        if (!attribute) return "unmodelled " + in_quotes(unmodelled);
        return std::string(attribute_name(*attribute)) + (fine ? " fine" : "");
    }
};

Result<Entry> read_entry(const JsonNode& node, std::size_t index, const std::vector<Entry>& previous) {
    PREVIS_CHECK(node.expect_object({"slot", "attribute", "fine", "default", "ranges", "unmodelled"}));
    if (!node.has("slot")) return fail_at(node, "missing field \"slot\"");
    PREVIS_TRY(slot, node.child("slot").as_int(1, kSlotsPerUniverse));
    for (const Entry& p : previous)
        if (p.slot == slot)
            return fail_at(node.child("slot"), "slot " + std::to_string(slot) + " is already used by channels[" +
                                                   std::to_string(p.index) + "] (" + p.label() + ")");
    Entry e{node, index, slot, std::nullopt, false, {}};

    if (node.has("unmodelled")) {
        for (const char* key : {"attribute", "fine", "default", "ranges"})
            if (node.has(key))
                return fail_at(node.child(key), "field " + in_quotes(key) + " does not apply to an unmodelled entry");
        PREVIS_TRY(what, node.child("unmodelled").as_string());
        e.unmodelled = what;
        return e;
    }

    PREVIS_TRY(name, node.string("attribute"));
    e.attribute = parse_attribute(name);
    if (!e.attribute)
        return fail_at(node.child("attribute"), "unknown attribute " + in_quotes(name) + " (" + attribute_list() + ")");
    PREVIS_TRY(fine, boolean(node, "fine", false));
    e.fine = fine;
    if (e.fine)
        for (const char* key : {"default", "ranges"})
            if (node.has(key))
                return fail_at(node.child(key), "field " + in_quotes(key) +
                                                    " does not apply to a fine entry (the coarse " + name +
                                                    " entry holds the channel's default and ranges)");
    for (const Entry& p : previous)
        if (p.attribute == e.attribute && p.fine == e.fine)
            return fail_at(node.child("attribute"), e.label() + " is already on slot " + std::to_string(p.slot) +
                                                        " (channels[" + std::to_string(p.index) + "])");
    return e;
}

std::string dmx_text(std::uint32_t from, std::uint32_t to) {
    return "[" + std::to_string(from) + ", " + std::to_string(to) + "]";
}

Result<std::pair<std::uint32_t, std::uint32_t>> read_dmx(const JsonNode& node, std::uint32_t max) {
    const nlohmann::json& v = node.value();
    if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
        return fail_at(node, "expected [from, to] in whole DMX values, got " + describe(v));
    const double from = v[0].get<double>(), to = v[1].get<double>();
    const std::string text = "[" + v[0].dump() + ", " + v[1].dump() + "]";
    if (from < 0 || to > max)
        return fail_at(node, text + " is outside the channel's " +
                                 (max == 255 ? "8-bit range 0..255" : "16-bit range 0..65535"));
    if (from > to) return fail_at(node, text + " runs backwards (from is above to)");
    return std::pair{std::uint32_t(from), std::uint32_t(to)};
}

Result<DmxRange> read_range(const JsonNode& node, const DmxChannel& channel, const FixtureType& type) {
    PREVIS_CHECK(node.expect_object({"dmx", "kind", "physical", "slot"}));
    const std::string attribute(attribute_name(channel.attribute));
    if (!node.has("dmx")) return fail_at(node, "missing field \"dmx\"");
    PREVIS_TRY(dmx, read_dmx(node.child("dmx"), channel.max_value()));
    PREVIS_TRY(kind_text, node.string("kind"));
    const std::optional<RangeKind> kind = parse_kind(kind_text);
    if (!kind)
        return fail_at(node.child("kind"), "unknown range kind " + in_quotes(kind_text) +
                                               " (linear, slot, spin, shake, open, closed or strobe)");
    const std::vector<RangeKind> allowed = kinds_for(channel.attribute);
    if (std::find(allowed.begin(), allowed.end(), *kind) == allowed.end()) {
        std::vector<std::string> names;
        for (RangeKind k : allowed) names.push_back(kind_name(k));
        return fail_at(node.child("kind"), "kind " + in_quotes(kind_text) + " does not apply to a " + attribute +
                                               " channel (" + join_or(names) + ")");
    }

    const bool takes_slot = *kind == RangeKind::slot || *kind == RangeKind::shake;
    const bool takes_physical = *kind == RangeKind::linear || *kind == RangeKind::spin || *kind == RangeKind::shake ||
                                *kind == RangeKind::strobe;
    if (node.has("slot") && !takes_slot)
        return fail_at(node.child("slot"), "field \"slot\" does not apply to a " + kind_text + " range");
    if (node.has("physical") && !takes_physical)
        return fail_at(node.child("physical"), "field \"physical\" does not apply to a " + kind_text + " range");

    DmxRange r;
    r.dmx_from = dmx.first;
    r.dmx_to = dmx.second;
    r.kind = *kind;
    if (takes_slot) {
        if (!node.has("slot")) return fail_at(node, "missing field \"slot\"");
        PREVIS_TRY(slot, node.child("slot").as_int(0, 9999));
        // read_channel has checked that the wheel exists.
        const WheelRef wheel = *wheel_of(channel.attribute, type);
        const int last = int(wheel.wheel->slots.size()) - 1;
        if (slot > last)
            return fail_at(node.child("slot"), "slot " + std::to_string(slot) + " is past the last slot of " +
                                                   wheel.where + " " + in_quotes(wheel.wheel->name) + " (0.." +
                                                   std::to_string(last) + ")");
        r.slot = slot;
    }
    if (takes_physical) {
        if (node.has("physical")) {
            PREVIS_TRY(physical, node.child("physical").as_vec2(physical_range(channel.attribute, *kind, type)));
            r.from = physical.x;
            r.to = physical.y;
        } else if (*kind == RangeKind::linear) {
            // Every attribute that takes linear ranges has a default span.
            const glm::vec2 span = *default_physical(channel.attribute, type);
            r.from = span.x;
            r.to = span.y;
        } else {
            return fail_at(node, "missing field \"physical\"");
        }
    }
    return r;
}

Result<DmxChannel> read_channel(const Entry& coarse, const Entry* fine, const FixtureType& type) {
    const JsonNode& node = coarse.node;
    DmxChannel channel;
    channel.attribute = *coarse.attribute;
    channel.coarse = coarse.slot - 1;
    if (fine) channel.fine = fine->slot - 1;
    const std::string name(attribute_name(channel.attribute));

    // The type must have what the channel drives.
    if (auto wheel = wheel_of(channel.attribute, type); wheel && !wheel->wheel)
        return fail_at(node.child("attribute"),
                       "a " + name + " channel needs " + wheel->where + ", which this type lacks");
    if (is_cmy(channel.attribute) && !type.cmy)
        return fail_at(node.child("attribute"), "a " + name + " channel needs CMY mixing (\"color\": {\"cmy\": true})");
    if (is_rgb(channel.attribute) && !type.rgb)
        return fail_at(node.child("attribute"), "a " + name + " channel needs RGB mixing (\"color\": {\"rgb\": true})");
    if (is_hazer(channel.attribute) && !(type.haze_percent > 0.0f))
        return fail_at(node.child("attribute"),
                       "a " + name + " channel needs a hazer's haze (\"physical\": {\"haze\": percent})");

    if (node.has("default")) {
        PREVIS_TRY(value, node.child("default").as_int(0, int(channel.max_value())));
        channel.default_value = std::uint32_t(value);
    }

    if (!node.has("ranges")) {
        const std::optional<glm::vec2> span = default_physical(channel.attribute, type);
        if (!span) return fail_at(node, "a " + name + " channel needs \"ranges\" (which DMX values do what)");
        DmxRange r;
        r.dmx_from = 0;
        r.dmx_to = channel.max_value();
        r.kind = RangeKind::linear;
        r.from = span->x;
        r.to = span->y;
        channel.ranges.push_back(r);
        return channel;
    }
    const JsonNode ranges = node.child("ranges");
    PREVIS_CHECK(ranges.expect_array());
    if (ranges.value().empty())
        return fail_at(ranges, "expected at least one range (leave \"ranges\" out for the default)");
    for (std::size_t i = 0; i < ranges.value().size(); ++i) {
        const JsonNode range_node = ranges.element(i);
        PREVIS_TRY(range, read_range(range_node, channel, type));
        for (std::size_t j = 0; j < channel.ranges.size(); ++j) {
            const DmxRange& other = channel.ranges[j];
            if (range.dmx_from <= other.dmx_to && other.dmx_from <= range.dmx_to)
                return fail_at(range_node.child("dmx"), dmx_text(range.dmx_from, range.dmx_to) + " overlaps ranges[" +
                                                            std::to_string(j) + "] " +
                                                            dmx_text(other.dmx_from, other.dmx_to));
        }
        channel.ranges.push_back(range);
    }
    std::sort(channel.ranges.begin(), channel.ranges.end(),
              [](const DmxRange& a, const DmxRange& b) { return a.dmx_from < b.dmx_from; });
    return channel;
}

Result<DmxMode> read_mode(const JsonNode& node, const FixtureType& type) {
    PREVIS_CHECK(node.expect_object({"name", "channels"}));
    DmxMode mode;
    PREVIS_TRY(name, node.non_empty_string("name", kMaxNameBytes));
    mode.name = name;
    if (!node.has("channels")) return fail_at(node, "missing field \"channels\"");
    const JsonNode channels = node.child("channels");
    PREVIS_CHECK(channels.expect_array());
    if (channels.value().empty()) return fail_at(channels, "a mode needs at least one channel");

    // First pass: what is on which slot, so that a coarse entry knows its resolution.
    std::vector<Entry> entries;
    for (std::size_t i = 0; i < channels.value().size(); ++i) {
        PREVIS_TRY(entry, read_entry(channels.element(i), i, entries));
        entries.push_back(std::move(entry));
    }
    auto find = [&](Attribute a, bool fine) -> const Entry* {
        for (const Entry& e : entries)
            if (e.attribute == a && e.fine == fine) return &e;
        return nullptr;
    };
    for (const Entry& e : entries) {
        if (e.fine && !find(*e.attribute, false)) {
            const std::string a(attribute_name(*e.attribute));
            return fail_at(e.node, "fine " + a + " entry on slot " + std::to_string(e.slot) + " has no coarse " + a +
                                       " entry in this mode");
        }
    }

    // The footprint is the highest slot; every slot below it is described.
    for (const Entry& e : entries) mode.footprint = std::max(mode.footprint, e.slot);
    for (int slot = 1; slot <= mode.footprint; ++slot) {
        if (std::none_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.slot == slot; }))
            return fail_at(channels, "slot " + std::to_string(slot) + " has no entry (every slot up to the footprint " +
                                         std::to_string(mode.footprint) +
                                         " needs one; \"unmodelled\" marks one previs ignores)");
    }

    for (const Entry& e : entries) {
        if (!e.attribute || e.fine) continue;
        PREVIS_TRY(channel, read_channel(e, find(*e.attribute, true), type));
        mode.channels.push_back(std::move(channel));
    }
    std::sort(mode.channels.begin(), mode.channels.end(),
              [](const DmxChannel& a, const DmxChannel& b) { return a.coarse < b.coarse; });
    return mode;
}

Result<DimmerCurve> read_dimmer_curve(const JsonNode& node) {
    PREVIS_TRY(text, node.as_string());
    if (text == "linear") return DimmerCurve::linear;
    if (text == "square") return DimmerCurve::square;
    if (text == "s_curve") return DimmerCurve::s_curve;
    return fail_at(node, "unknown dimmer curve " + in_quotes(text) + " (linear, square or s_curve)");
}

}  // namespace

Result<FixtureType> load_fixture_type(const std::filesystem::path& file, const std::filesystem::path& gobo_dir) {
    if (has_extension(file, ".gdtf")) return load_gdtf_type(file);
    if (has_extension(file, ".qxf")) return load_qxf_fixture_type(file);
    PREVIS_TRY(json, parse_json_file(file));
    const JsonNode root(json, file.string(), "");
    // An Open Fixture Library file is JSON too; it says so in its schema.
    if (json.is_object() && json.contains("$schema") && json["$schema"].is_string() &&
        json["$schema"].get<std::string>().find("open-fixture-library") != std::string::npos)
        return fail(file.string() +
                    ": an Open Fixture Library file, which previs does not read: export the fixture from the "
                    "Open Fixture Library as GDTF (.gdtf) or QLC+ (.qxf), which previs reads");
    PREVIS_CHECK(root.expect_object(
        {"manufacturer", "name", "notes", "physical", "color", "gobo_wheels", "prism_wheel", "dimmer_curve", "modes"}));
    FixtureType type;
    PREVIS_TRY(manufacturer, root.non_empty_string("manufacturer", kMaxNameBytes));
    PREVIS_TRY(name, root.non_empty_string("name", kMaxNameBytes));
    type.manufacturer = manufacturer;
    type.name = name;
    if (root.has("notes")) PREVIS_CHECK(root.child("notes").as_string());
    if (root.has("physical")) PREVIS_CHECK(read_physical(root.child("physical"), type));
    const GoboFolders folders{gobo_dir, file.parent_path()};
    if (root.has("color")) PREVIS_CHECK(read_color(root.child("color"), type, folders));

    if (root.has("gobo_wheels")) {
        const JsonNode wheels = root.child("gobo_wheels");
        PREVIS_CHECK(wheels.expect_array());
        if (wheels.value().size() > 2)
            return fail_at(wheels,
                           "at most two gobo wheels (Gobo1, Gobo2), got " + std::to_string(wheels.value().size()));
        for (std::size_t i = 0; i < wheels.value().size(); ++i) {
            PREVIS_TRY(wheel, read_wheel(wheels.element(i), WheelKind::gobo, "Gobo " + std::to_string(i + 1), folders));
            type.gobo_wheels.push_back(std::move(wheel));
        }
    }
    if (root.has("prism_wheel")) {
        PREVIS_TRY(prism, read_wheel(root.child("prism_wheel"), WheelKind::prism, "Prism", folders));
        type.prism_wheel = std::move(prism);
    }
    if (root.has("dimmer_curve")) {
        PREVIS_TRY(curve, read_dimmer_curve(root.child("dimmer_curve")));
        type.dimmer_curve = curve;
    }

    if (!root.has("modes")) return fail_at(root, "missing field \"modes\"");
    const JsonNode modes = root.child("modes");
    PREVIS_CHECK(modes.expect_array());
    if (modes.value().empty()) return fail_at(modes, "a fixture type needs at least one mode");
    for (std::size_t i = 0; i < modes.value().size(); ++i) {
        const JsonNode node = modes.element(i);
        PREVIS_TRY(mode, read_mode(node, type));
        if (type.find_mode(mode.name))
            return fail_at(node.child("name"), "duplicate mode name " + in_quotes(mode.name));
        type.modes.push_back(std::move(mode));
    }
    return type;
}

}  // namespace previs::io
