// The .qxf document: its header, channels and capabilities checked and bounded, the physical
// data, and each mode's channel list placed onto DMX offsets (16-bit pairs joined), with the
// losses of the whole import. qxf_channel.cpp maps each channel.
#include "previs/io/qxf_file.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>

#include "input.hpp"
#include "previs/core/photometry.hpp"
#include "previs/core/dmx.hpp"
#include "qxf_reader.hpp"
#include "xml_reader.hpp"

namespace previs::io {

namespace {

using qxf::Capability;
using qxf::Channel;
using qxf::Losses;

// Far above any real definition (the largest in qlcplus-data has a few hundred channels).
constexpr std::size_t kMaxChannels = 2048;
constexpr std::size_t kMaxModes = 256;
constexpr std::size_t kMaxCapabilities = 256;  // 8-bit ranges that do not overlap
constexpr int kAssumedFixedBeamDeg = 25;
constexpr float kAssumedHazePercent = 40.0f;  // the built-in hazer's (lighting/profiles/hazer.json)
constexpr float kMaxBeamDeg = 179.0f;         // the model's beam is a cone, below 180 degrees

// The element's text without the blanks around it.
std::string trimmed_text(const pugi::xml_node& node) {
    std::string_view s = node.child_value();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return std::string(s);
}

std::string range_text(int min, int max) { return "[" + std::to_string(min) + ", " + std::to_string(max) + "]"; }

Result<Capability> read_capability(const XmlFile& xml, const pugi::xml_node& node) {
    Capability k;
    PREVIS_TRY(min, xml.integer(node, "Min", std::nullopt, 0, 255));
    PREVIS_TRY(max, xml.integer(node, "Max", std::nullopt, 0, 255));
    if (min > max) return xml.fail(node, "Min " + std::to_string(min) + " is above Max " + std::to_string(max));
    k.min = int(min);
    k.max = int(max);
    k.preset = node.attribute("Preset").as_string();
    // Files before QLC+ 4.12 name a gobo image in Res and colours in Color and Color2.
    k.res1 = node.attribute("Res1") ? node.attribute("Res1").as_string() : node.attribute("Res").as_string();
    k.res2 = node.attribute("Res2").as_string();
    if (k.res1.empty()) k.res1 = node.attribute("Color").as_string();
    if (k.res2.empty()) k.res2 = node.attribute("Color2").as_string();
    k.text = trimmed_text(node);
    return k;
}

Result<Channel> read_channel(const XmlFile& xml, const pugi::xml_node& node) {
    Channel c;
    c.name = node.attribute("Name").as_string();
    if (c.name.empty()) return xml.fail(node, "a <Channel> needs a Name");
    c.preset = node.attribute("Preset").as_string();
    if (node.attribute("Default")) {
        PREVIS_TRY(value, xml.integer(node, "Default", std::nullopt, 0, 255));
        c.default_value = int(value);
    }
    if (const pugi::xml_node group = node.child("Group")) {
        PREVIS_TRY(byte, xml.integer(group, "Byte", 0, 0, 1));
        c.fine = byte == 1;
        c.group = trimmed_text(group);
    }
    c.colour = trimmed_text(node.child("Colour"));
    std::vector<pugi::xml_node> nodes;
    for (const pugi::xml_node k : node.children("Capability")) {
        if (nodes.size() == kMaxCapabilities)
            return xml.fail(node, "more than " + std::to_string(kMaxCapabilities) + " <Capability>");
        PREVIS_TRY(capability, read_capability(xml, k));
        for (std::size_t j = 0; j < c.capabilities.size(); ++j) {
            const Capability& other = c.capabilities[j];
            if (capability.min <= other.max && other.min <= capability.max)
                return xml.fail(k, range_text(capability.min, capability.max) + " overlaps " +
                                       element_path(nodes[j]).substr(element_path(node).size() + 1) + " " +
                                       range_text(other.min, other.max));
        }
        c.capabilities.push_back(std::move(capability));
        nodes.push_back(k);
    }
    std::sort(c.capabilities.begin(), c.capabilities.end(),
              [](const Capability& a, const Capability& b) { return a.min < b.min; });
    return c;
}

// ---------------------------------------------------------------------------------------------
// Physical data

Result<void> read_physical(const XmlFile& xml, const pugi::xml_node& physical, const std::vector<Channel>& channels,
                           const std::string& kind, FixtureType& type, Losses& losses) {
    const auto assumed = [&](const std::string& what) {
        losses.add("physical value not in the file, assumed", "physical values not in the file, assumed", what);
    };
    const auto drives = [&](std::string_view motion) {
        return std::any_of(channels.begin(), channels.end(),
                           [&](const Channel& c) { return qxf::motion_of(c) == motion; });
    };
    const pugi::xml_node bulb = physical.child("Bulb"), size = physical.child("Dimensions"),
                         lens = physical.child("Lens"), focus = physical.child("Focus");
    PREVIS_TRY(lumens, xml.number(bulb, "Lumens", 0.0f, Range::closed(0, 1e7f)));
    PREVIS_TRY(kelvin, xml.number(bulb, "ColourTemperature", 0.0f, Range::closed(0, 1e5f)));
    PREVIS_TRY(width, xml.number(size, "Width", 0.0f, Range::closed(0, 1e4f)));
    PREVIS_TRY(height, xml.number(size, "Height", 0.0f, Range::closed(0, 1e4f)));
    PREVIS_TRY(depth, xml.number(size, "Depth", 0.0f, Range::closed(0, 1e4f)));
    PREVIS_TRY(degrees_min_given, xml.number(lens, "DegreesMin", 0.0f, Range::closed(0, 1e5f)));
    PREVIS_TRY(degrees_max_given, xml.number(lens, "DegreesMax", 0.0f, Range::closed(0, 1e5f)));
    PREVIS_TRY(pan_max, xml.number(focus, "PanMax", 0.0f, Range::closed(0, 1e5f)));
    PREVIS_TRY(tilt_max, xml.number(focus, "TiltMax", 0.0f, Range::closed(0, 1e5f)));
    // Continuous tilt (540), a sphere's 360 degree "beam": more than the model holds.
    const auto within = [&](float value, float most, const char* what) {
        if (value <= most) return value;
        losses.add("physical value beyond what previs models, the largest used",
                   "physical values beyond what previs models, the largest used",
                   std::string(what) + " " + format_number(value) + " (" + format_number(most) + ")");
        return most;
    };
    const float pan = within(pan_max, 720.0f, "PanMax"), tilt = within(tilt_max, 360.0f, "TiltMax");
    float degrees_min = within(degrees_min_given, kMaxBeamDeg, "DegreesMin");
    float degrees_max = within(degrees_max_given, kMaxBeamDeg, "DegreesMax");

    const bool smoke = kind == "Smoke" || kind == "Hazer";
    if (smoke) {
        // As the built-in hazer: no light, a box for a body, and a haze for its output and fan.
        type.luminous_flux_lm = 0.0f;
        type.haze_percent = kAssumedHazePercent;
        losses.add("haze at full output not in the file, assumed", "haze at full output not in the file, assumed",
                   format_number(kAssumedHazePercent) + " %");
    } else if (lumens > 0.0f) {
        type.luminous_flux_lm = lumens;
    } else {
        assumed("luminous flux " + format_number(type.luminous_flux_lm) + " lm");
    }
    if (kelvin > 0.0f && !smoke)
        losses.add("lamp colour temperature not modelled (white light)",
                   "lamp colour temperatures not modelled (white light)", format_number(kelvin) + " K");
    // QLC+ leaves a dimension it does not know at 0.
    const glm::vec3 mm{width, depth, height};
    for (int i = 0; i < 3; ++i)
        if (mm[i] > 0.0f) type.body_size[i] = std::max(mm[i] / 1000.0f, 0.01f);

    // "0 to 3.8": a fixed 3.8 degree beam. Nothing at all: previs's zoom range where the fixture
    // zooms, a fixed beam where it does not.
    if (degrees_min > degrees_max) std::swap(degrees_min, degrees_max);
    if (degrees_max > 0.0f) {
        type.zoom_max_deg = degrees_max;
        type.zoom_min_deg = degrees_min > 0.0f ? degrees_min : degrees_max;
    } else if (drives("Zoom")) {
        assumed("beam angle " + format_number(type.zoom_min_deg) + " to " + format_number(type.zoom_max_deg) +
                " degrees");
    } else {
        type.zoom_min_deg = type.zoom_max_deg = float(kAssumedFixedBeamDeg);
        assumed("beam angle " + std::to_string(kAssumedFixedBeamDeg) + " degrees");
    }
    // A travel of 0 with the channel is one the file does not know (a moving head's is assumed);
    // without it, a light focused by hand in its yoke (a PAR): the yoke's travel, which the look
    // sets and DMX never drives. A hazer has no yoke.
    const auto travel = [&](float given, std::string_view channel, std::string_view name, float yoke, float& range) {
        if (given > 0.0f) range = given;
        else if (drives(channel)) assumed(std::string(name) + " range " + format_number(range) + " degrees");
        else range = smoke ? 0.0f : yoke;
    };
    travel(pan, "Pan", "pan", kHandFocusPanRangeDeg, type.pan_range_deg);
    travel(tilt, "Tilt", "tilt", kHandFocusTiltRangeDeg, type.tilt_range_deg);
    if (std::string_view(focus.attribute("Type").as_string()) == "Mirror")
        losses.add("moving mirror (a scanner) drawn as a moving head", "moving mirrors drawn as moving heads",
                   "Focus Type Mirror");
    // QLC+'s lens degrees are beam angles; the field is a sharp lens's, or a wash's soft profile
    // (fixture-type-format.md, "Photometry").
    const bool wash = kind == "Color Changer" || kind.starts_with("LED Bar");
    type.field_to_beam_narrow = type.field_to_beam_wide = wash ? kWashFieldToBeam : kDefaultFieldToBeam;
    return {};
}

// ---------------------------------------------------------------------------------------------
// Modes

bool same_attributes(const pugi::xml_node& a, const pugi::xml_node& b) {
    auto x = a.attributes_begin(), y = b.attributes_begin();
    for (; x != a.attributes_end() && y != b.attributes_end(); ++x, ++y)
        if (std::string_view(x->name()) != y->name() || std::string_view(x->value()) != y->value()) return false;
    return x == a.attributes_end() && y == b.attributes_end();
}

bool same_physical(const pugi::xml_node& a, const pugi::xml_node& b) {
    for (const char* part : {"Bulb", "Dimensions", "Lens", "Focus"})
        if (!same_attributes(a.child(part), b.child(part))) return false;
    return true;
}

// The heads the modes' channels drive (DmxChannel::cell), as cells in a row along the fixture's
// width (its <Dimensions> Width, else previs's default body), each at the centre of its share of
// it, facing as the fixture does, with an even share of the flux: QLC+ says no more of where
// they are.
void place_heads(FixtureType& type) {
    int cells = 0;
    for (const DmxMode& m : type.modes)
        for (const DmxChannel& c : m.channels)
            if (c.cell) cells = std::max(cells, *c.cell + 1);
    if (cells < 2) return;
    const float width = type.body_size.x;
    for (int k = 0; k < cells; ++k) {
        FixtureCell cell;
        cell.name = "Head " + std::to_string(k + 1);
        cell.position = glm::vec3(width * ((float(k) + 0.5f) / float(cells) - 0.5f), 0.0f, 0.0f);
        cell.flux_share = 1.0f / float(cells);
        type.cells.push_back(std::move(cell));
    }
}

Result<DmxMode> read_mode(const XmlFile& xml, const pugi::xml_node& node, const std::vector<Channel>& channels,
                          const std::vector<qxf::Mapped>& mapped, Losses& losses) {
    DmxMode mode;
    mode.name = node.attribute("Name").as_string();
    if (mode.name.empty()) return xml.fail(node, "a <Mode> needs a Name");
    // Which channel is at each offset (QLC+'s Number, from 0); kMissing where the mode names a
    // channel the fixture lacks.
    constexpr std::size_t kMissing = std::size_t(-1);
    std::vector<std::optional<std::size_t>> at;
    const auto slot_name = [&](std::size_t i) {
        return i == kMissing ? std::string("a missing channel") : channels[i].name;
    };
    for (const pugi::xml_node entry : node.children("Channel")) {
        PREVIS_TRY(number, xml.integer(entry, "Number", std::nullopt, 0, kSlotsPerUniverse - 1));
        const std::string name = trimmed_text(entry);
        const auto found =
            std::find_if(channels.begin(), channels.end(), [&](const Channel& c) { return c.name == name; });
        if (at.size() <= std::size_t(number)) at.resize(std::size_t(number) + 1);
        if (at[std::size_t(number)])
            return xml.fail(entry, "Number " + std::to_string(number) + " is already " +
                                       in_quotes(slot_name(*at[std::size_t(number)])));
        // QLC+ leaves such a slot empty; it is still one of the fixture's.
        if (found == channels.end()) {
            losses.add("mode channel naming no channel of the fixture (slot not modelled)",
                       "mode channels naming no channel of the fixture (slot not modelled)",
                       mode.name + ": " + excerpt(name, 60));
            at[std::size_t(number)] = kMissing;
            continue;
        }
        at[std::size_t(number)] = std::size_t(found - channels.begin());
    }
    if (at.empty()) return xml.fail(node, "no <Channel>");
    for (std::size_t n = 0; n < at.size(); ++n)
        if (!at[n])
            return xml.fail(node, "no channel at Number " + std::to_string(n) + " (the mode's channels run from 0 to " +
                                      std::to_string(at.size() - 1) + ")");
    mode.footprint = int(at.size());

    const auto not_modelled = [&](const std::string& name) {
        losses.add("channel not modelled", "channels not modelled", name);
    };
    // A mode of several <Head>s: head h's level and colour channels drive cell h (the fixture's
    // cells, read_qxf_type); channels outside every head drive the whole fixture.
    std::vector<std::optional<int>> head_of(at.size());
    int heads = 0;
    for (const pugi::xml_node head : node.children("Head")) {
        for (const pugi::xml_node entry : head.children("Channel")) {
            const std::string text = trimmed_text(entry);
            int number = -1;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
            if (ec != std::errc() || end != text.data() + text.size() || number < 0 || number >= kSlotsPerUniverse)
                return xml.fail(entry, "expected a channel Number 0..511, got " + in_quotes(excerpt(text, 40)));
            if (std::size_t(number) < head_of.size()) head_of[std::size_t(number)] = heads;
        }
        ++heads;
    }
    if (heads < 2) std::fill(head_of.begin(), head_of.end(), std::nullopt);
    const auto cell_at = [&](std::size_t offset, Attribute a) {
        return cell_attribute(a) ? head_of[offset] : std::nullopt;
    };
    // Coarse channels first, so that a fine one finds its pair wherever it comes.
    for (std::size_t offset = 0; offset < at.size(); ++offset) {
        if (*at[offset] == kMissing) continue;
        const qxf::Mapped& m = mapped[*at[offset]];
        const std::string& name = channels[*at[offset]].name;
        if (!m.attribute) {
            if (m.lost) not_modelled(name);
            continue;
        }
        if (m.fine) continue;
        const std::optional<int> cell = cell_at(offset, *m.attribute);
        if (std::any_of(mode.channels.begin(), mode.channels.end(),
                        [&](const DmxChannel& c) { return c.attribute == *m.attribute && c.cell == cell; })) {
            losses.add("repeated channel not modelled (another head's, or a second of a kind)",
                       "repeated channels not modelled (another head's, or a second of a kind)", name);
            continue;
        }
        mode.channels.push_back({*m.attribute, int(offset), std::nullopt, m.default_value, m.ranges, cell});
    }
    for (std::size_t offset = 0; offset < at.size(); ++offset) {
        if (*at[offset] == kMissing) continue;
        const qxf::Mapped& m = mapped[*at[offset]];
        if (!m.attribute || !m.fine) continue;
        const std::optional<int> cell = cell_at(offset, *m.attribute);
        const auto coarse = std::find_if(mode.channels.begin(), mode.channels.end(), [&](const DmxChannel& c) {
            return c.attribute == *m.attribute && c.cell == cell;
        });
        if (coarse == mode.channels.end() || coarse->fine) {
            not_modelled(channels[*at[offset]].name);
            continue;
        }
        // An 8-bit value v of the file covers v * 256 .. v * 256 + 255 of the pair.
        coarse->fine = int(offset);
        coarse->default_value *= 256;
        for (DmxRange& r : coarse->ranges) {
            r.dmx_from *= 256;
            r.dmx_to = r.dmx_to * 256 + 255;
        }
    }
    std::sort(mode.channels.begin(), mode.channels.end(),
              [](const DmxChannel& a, const DmxChannel& b) { return a.coarse < b.coarse; });

    return mode;
}

// QLC+ writes the five XML entities and character references in element text.
std::string unescaped(std::string_view s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '&') {
            out += s[i];
            continue;
        }
        const std::size_t end = s.find(';', i);
        if (end == std::string_view::npos || end - i > 8) {
            out += s[i];
            continue;
        }
        const std::string_view entity = s.substr(i + 1, end - i - 1);
        static constexpr std::pair<std::string_view, char> kNamed[] = {
            {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
        bool done = false;
        for (const auto& [name, c] : kNamed)
            if (entity == name) out += c, done = true;
        if (!done && entity.size() > 1 && entity[0] == '#') {
            const long code = std::strtol(std::string(entity.substr(1)).c_str(), nullptr, 10);
            if (code > 0 && code < 128) out += char(code), done = true;
        }
        if (!done) {
            out += s[i];
            continue;
        }
        i = end;
    }
    return out;
}

}  // namespace

namespace qxf {

void Losses::add(const std::string& one, const std::string& many, const std::string& item) {
    auto kind = std::find_if(kinds_.begin(), kinds_.end(), [&](const Kind& k) { return k.one == one; });
    if (kind == kinds_.end()) kind = kinds_.insert(kinds_.end(), Kind{one, many, {}});
    if (std::find(kind->items.begin(), kind->items.end(), item) == kind->items.end()) kind->items.push_back(item);
}

std::vector<std::string> Losses::lines() const {
    constexpr std::size_t kListed = 8;
    std::vector<std::string> out;
    for (const Kind& k : kinds_) {
        std::string line = std::to_string(k.items.size()) + " " + (k.items.size() == 1 ? k.one : k.many) + ": ";
        for (std::size_t i = 0; i < k.items.size() && i < kListed; ++i) line += (i ? ", " : "") + k.items[i];
        if (k.items.size() > kListed) line += ", and " + std::to_string(k.items.size() - kListed) + " more";
        out.push_back(std::move(line));
    }
    return out;
}

}  // namespace qxf

std::filesystem::path qlcplus_dir() {
    if (const char* dir = std::getenv("PREVIS_QLCPLUS_DIR")) return dir;
    return "/usr/share/qlcplus";
}

Result<FixtureType> load_qxf_fixture_type(const std::filesystem::path& file) {
    PREVIS_TRY(text, read_input_file(file, "QLC+ fixture definition", kMaxXmlBytes, "cannot open file"));
    PREVIS_TRY(xml, parse_xml(text, file.string()));
    const pugi::xml_node root = xml.root();
    if (std::string_view(root.name()) != "FixtureDefinition")
        return xml.fail(root, "not a QLC+ fixture definition (expected <FixtureDefinition>)");

    FixtureType type;
    type.manufacturer = trimmed_text(root.child("Manufacturer"));
    type.name = trimmed_text(root.child("Model"));
    if (type.manufacturer.empty()) return xml.fail(root, "no <Manufacturer>");
    if (type.name.empty()) return xml.fail(root, "no <Model>");
    const std::string kind = trimmed_text(root.child("Type"));
    Losses losses;

    std::vector<Channel> channels;
    for (const pugi::xml_node node : root.children("Channel")) {
        if (channels.size() == kMaxChannels)
            return xml.fail(root, "more than " + std::to_string(kMaxChannels) + " <Channel>");
        PREVIS_TRY(channel, read_channel(xml, node));
        // QLC+ keeps the first; a mode naming it gets that one.
        if (std::any_of(channels.begin(), channels.end(), [&](const Channel& c) { return c.name == channel.name; })) {
            losses.add("channel defined twice, the first used", "channels defined twice, the first used", channel.name);
            continue;
        }
        channels.push_back(std::move(channel));
    }
    if (channels.empty()) return xml.fail(root, "no <Channel>");

    std::vector<pugi::xml_node> modes;
    for (const pugi::xml_node node : root.children("Mode")) {
        if (modes.size() == kMaxModes) return xml.fail(root, "more than " + std::to_string(kMaxModes) + " <Mode>");
        modes.push_back(node);
    }
    if (modes.empty()) return xml.fail(root, "no <Mode>");

    // The fixture's physical data, else its first mode's; a mode's own differing is a loss.
    pugi::xml_node physical = root.child("Physical");
    for (const pugi::xml_node m : modes) {
        const pugi::xml_node own = m.child("Physical");
        if (!own) continue;
        if (!physical) physical = own;
        else if (!same_physical(physical, own))
            losses.add("mode with separate physical data (the fixture's used)",
                       "modes with separate physical data (the fixture's used)", m.attribute("Name").as_string());
    }
    if (physical) {
        PREVIS_CHECK(read_physical(xml, physical, channels, kind, type, losses));
    } else {
        losses.add("physical data not in the file, previs's defaults used",
                   "physical data not in the file, previs's defaults used", "<Physical>");
    }

    qxf::Wheels wheels{type, {file.parent_path() / "gobos", qlcplus_dir() / "gobos"}, nullptr, {}, nullptr};
    const std::vector<qxf::Mapped> mapped = qxf::map_channels(channels, wheels, losses);
    // A mode listing no channel takes no slot: it is left out, and costs the fixture only when it
    // is the fixture's every mode (as the GDTF reader does).
    std::vector<std::string> empty_modes;
    for (const pugi::xml_node node : modes) {
        if (!node.child("Channel") && !node.attribute("Name").empty()) {
            const std::string name = node.attribute("Name").as_string();
            losses.add("mode with no <Channel> (left out)", "modes with no <Channel> (left out)", name);
            empty_modes.push_back(in_quotes(name));
            continue;
        }
        PREVIS_TRY(mode, read_mode(xml, node, channels, mapped, losses));
        if (type.find_mode(mode.name)) return xml.fail(node, "a second <Mode> of this Name");
        type.modes.push_back(std::move(mode));
    }
    if (type.modes.empty()) {
        std::string names;
        for (const std::string& m : empty_modes) names += (names.empty() ? "" : ", ") + m;
        return xml.fail(root, "no <Mode> lists a <Channel>: " + names);
    }
    place_heads(type);
    if (auto names = check_names(type); !names) return xml.fail(root, names.error().message);
    type.import_losses = losses.lines();
    return type;
}

QxfHeader read_qxf_header(const std::filesystem::path& file) {
    // The three elements come right after <Creator> in every file QLC+ writes.
    constexpr std::size_t kHead = 8192;
    std::ifstream in(file, std::ios::binary);
    std::string head(kHead, '\0');
    in.read(head.data(), std::streamsize(kHead));
    head.resize(std::size_t(in.gcount()));
    const auto element = [&](std::string_view tag) {
        const std::string open = "<" + std::string(tag) + ">", close = "</" + std::string(tag) + ">";
        const std::size_t from = head.find(open);
        if (from == std::string::npos) return std::string();
        const std::size_t to = head.find(close, from);
        if (to == std::string::npos) return std::string();
        return unescaped(std::string_view(head).substr(from + open.size(), to - from - open.size()));
    };
    return {element("Manufacturer"), element("Model"), element("Type")};
}

}  // namespace previs::io
