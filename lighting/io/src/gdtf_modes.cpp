// GDTF DMX modes onto previs's: each DMX channel of the first DMX break becomes one DmxChannel of
// the attribute its logical channel drives; its channel functions and channel sets become the
// channel's DMX ranges (linear, wheel slots, spin, shake, shutter open/closed/strobe). Functions
// previs has no meaning for leave a gap in the channel (decode() ignores values there) and are
// listed among the losses.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <vector>

#include "gdtf_reader.hpp"
#include "input.hpp"
#include "json_reader.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/param.hpp"
#include "previs/core/text.hpp"

namespace previs::io::gdtf {

namespace {

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// A GDTF channel function or channel set: a DMX span and a physical span.
struct Span {
    pugi::xml_node node;
    std::uint32_t dmx_from = 0;
    std::uint32_t dmx_to = 0;
    float physical_from = 0.0f;
    float physical_to = 1.0f;
    bool has_physical = false;
};

// A channel's sets or functions in DMX order, each reaching to the next one's start (the last to
// `end`); a node whose DMXFrom lies outside [begin, end] or repeats another's is left out.
Result<std::vector<Span>> spans(const ReadContext& c, const pugi::xml_node& parent, const char* child, int bytes,
                                std::uint32_t begin, std::uint32_t end, std::size_t& dropped) {
    std::vector<Span> out;
    for (pugi::xml_node n : parent.children(child)) {
        Span s;
        s.node = n;
        const auto from_text = c.xml.text(n, "DMXFrom");
        const auto from = parse_dmx_value(from_text.value_or("0/1"), bytes);
        if (!from)
            return c.xml.fail(n,
                              "DMXFrom: expected a DMX value such as 128/1, got \"" + excerpt(*from_text, 40) + "\"");
        s.dmx_from = *from;
        if (s.dmx_from < begin || s.dmx_from > end ||
            std::any_of(out.begin(), out.end(), [&](const Span& o) { return o.dmx_from == s.dmx_from; })) {
            ++dropped;
            continue;
        }
        const auto pf = c.xml.text(n, "PhysicalFrom"), pt = c.xml.text(n, "PhysicalTo");
        if (pf || pt) {
            PREVIS_TRY(f, c.xml.number(n, "PhysicalFrom", 0.0f, Range::closed(-1e6f, 1e6f)));
            PREVIS_TRY(t, c.xml.number(n, "PhysicalTo", 1.0f, Range::closed(-1e6f, 1e6f)));
            s.physical_from = f;
            s.physical_to = t;
            s.has_physical = true;
        }
        out.push_back(s);
    }
    std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) { return a.dmx_from < b.dmx_from; });
    for (std::size_t i = 0; i < out.size(); ++i) out[i].dmx_to = i + 1 < out.size() ? out[i + 1].dmx_from - 1 : end;
    return out;
}

std::string attribute_of(const pugi::xml_node& n) { return n.attribute("Attribute").as_string(); }

// A level (0..1) from a physical value that may be in percent or in any other span.
struct LevelScale {
    float lo = 0.0f, hi = 1.0f;
    float operator()(float v) const { return hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0f, 1.0f) : 0.0f; }
};

LevelScale level_scale(const std::vector<Span>& functions, std::string_view attribute) {
    float lo = 0.0f, hi = 1.0f;
    for (const Span& f : functions)
        if (attribute_of(f.node) == attribute) {
            lo = std::min({lo, f.physical_from, f.physical_to});
            hi = std::max({hi, f.physical_from, f.physical_to});
        }
    if (lo >= 0.0f && hi <= 1.0f) return {0.0f, 1.0f};
    if (lo >= 0.0f && hi <= 100.0f) return {0.0f, 100.0f};
    return {lo, hi};
}

constexpr float kDegPerSecondPerRpm = 6.0f;

// The previs slot of a channel set, or nullopt where it names none of the wheel's; `zero_based`
// for files that number from 0.
std::optional<int> slot_of(const pugi::xml_node& set, bool zero_based, const WheelNumbering& numbering, int slots) {
    const pugi::xml_attribute a = set.attribute("WheelSlotIndex");
    if (!a) return std::nullopt;
    const int index = a.as_int(-1) + (zero_based ? 1 : 0);
    if (index < 1 || index > numbering.gdtf_slots) return std::nullopt;
    const int slot = index - numbering.offset;
    if (slot < 0 || slot >= slots) return std::nullopt;
    return slot;
}

// Whether a wheel function's sets number the wheel's `count` slots from 0, as some files do
// (SOURCES.md): they use 0 and never reach `count`. (Files numbering from 1 as the spec says use
// 0 for sets that select no slot.)
bool numbered_from_zero(const pugi::xml_node& function, int count) {
    bool zero = false;
    for (pugi::xml_node set : function.children("ChannelSet")) {
        const int index = set.attribute("WheelSlotIndex").as_int(-1);
        if (index >= count) return false;
        zero = zero || (set.attribute("WheelSlotIndex") && index == 0);
    }
    return zero;
}

// A prism channel without a prism wheel names its prisms in its channel sets ("3 facet prism",
// "6 - facet linear prism"): the wheel is made from them, one slot a prism.
int prism_slot_from_name(FixtureType& type, const std::string& name, Losses& losses) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (lower.find("open") != std::string::npos || lower.empty()) return 0;
    int facets = 0;
    for (std::size_t i = 0; i < lower.size() && !facets; ++i)
        if (std::isdigit(static_cast<unsigned char>(lower[i]))) facets = std::atoi(lower.c_str() + i);
    if (facets < 2 || facets > 64) {
        losses.add("prisms without a facet count, taken as 3 facets", name);
        facets = 3;
    }
    if (!type.prism_wheel) type.prism_wheel = Wheel{"Prism", {WheelSlot{"Open", "", glm::vec3(1.0f), 0, false}}};
    for (std::size_t i = 1; i < type.prism_wheel->slots.size(); ++i)
        if (type.prism_wheel->slots[i].name == name) return int(i);
    WheelSlot slot;
    slot.name = name;
    slot.facets = facets;
    slot.linear_prism = lower.find("linear") != std::string::npos;
    type.prism_wheel->slots.push_back(slot);
    return int(type.prism_wheel->slots.size() - 1);
}

bool is_level(Attribute a) {
    switch (a) {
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
        case Attribute::Haze1:
        case Attribute::Fan1: return true;
        default: return false;
    }
}

bool is_subtractive(Attribute a) {
    return a == Attribute::ColorSub_C || a == Attribute::ColorSub_M || a == Attribute::ColorSub_Y;
}

// The GDTF attribute of the indexed position a rotation channel holds (Gobo1Pos for
// Gobo1PosRotate) and of its continuous rotation.
std::string_view position_attribute(Attribute a) {
    switch (a) {
        case Attribute::Gobo1PosRotate: return "Gobo1Pos";
        case Attribute::Gobo2PosRotate: return "Gobo2Pos";
        case Attribute::Prism1PosRotate: return "Prism1Pos";
        default: return "";
    }
}

// The DMX ranges of one logical channel's functions on a channel of previs attribute `a`.
Result<void> read_functions(ReadContext& c, const pugi::xml_node& logical, Attribute a, int bytes,
                            DmxChannel& channel) {
    const std::uint32_t max = channel.max_value();
    const std::uint32_t full = bytes == 3 ? 0xFFFFFFu : max;
    std::size_t dropped = 0;
    PREVIS_TRY(functions, spans(c, logical, "ChannelFunction", bytes, 0, full, dropped));
    if (dropped) c.losses.add("mode-dependent or repeated channel functions (the first kept)", attribute_of(logical));
    // 24-bit channels are held at 16 bits: every value loses its lowest byte.
    const auto held = [&](std::uint32_t v) { return bytes == 3 ? v >> 8 : v; };
    const std::string main(attribute_name(a));
    const LevelScale level = level_scale(functions, is_level(a) ? main : "");

    for (const Span& f : functions) {
        const std::string fa = attribute_of(f.node);
        DmxRange r;
        r.dmx_from = held(f.dmx_from);
        r.dmx_to = held(f.dmx_to);
        const auto add = [&](DmxRange range) {
            if (range.dmx_from <= range.dmx_to) channel.ranges.push_back(range);
        };
        const auto sets = [&]() -> Result<std::vector<Span>> {
            std::size_t outside = 0;
            auto s = spans(c, f.node, "ChannelSet", bytes, f.dmx_from, f.dmx_to, outside);
            if (s && outside)
                c.losses.add("channel sets repeating a DMX value or outside their function (left out)", fa);
            return s;
        };

        if (a == Attribute::Pan || a == Attribute::Tilt || a == Attribute::Zoom) {
            if (fa != main) {
                c.losses.add("channel functions not modelled", fa);
                continue;
            }
            r.from = f.physical_from;
            r.to = f.physical_to;
            // A Zoom left at the spec's default physical range (0..1, written or not) is no zoom
            // of 0.1 to 1 degree but one whose range the file does not know: the Beam's angles
            // stay (read_beam_photometry put them in the type).
            if (a == Attribute::Zoom && r.from == 0.0f && r.to == 1.0f) {
                c.losses.add("Zoom without a physical range (the Beam's BeamAngle and FieldAngle used)", fa);
                r.from = r.to = c.type.zoom_min_deg;
            }
            add(r);
        } else if (is_level(a)) {
            if (fa != main) {
                c.losses.add("channel functions not modelled", fa);
                continue;
            }
            r.from = level(f.physical_from);
            r.to = level(f.physical_to);
            // A subtractive filter whose physical value falls as DMX rises gives the light it
            // passes (1 at DMX 0, the open white every such fixture rests at), not the filter's.
            if (is_subtractive(a) && f.physical_from > f.physical_to) {
                r.from = 1.0f - r.from;
                r.to = 1.0f - r.to;
                c.losses.add("subtractive filters given as the light they pass (read as filter levels)", fa);
            }
            add(r);
        } else if (a == Attribute::CTO) {
            if (fa != main) {
                c.losses.add("channel functions not modelled", fa);
                continue;
            }
            const float hot = std::max(f.physical_from, f.physical_to), warm = std::min(f.physical_from, f.physical_to);
            if (warm > 1.0f) {
                // In kelvin: full CTO is the warmest, none the coolest the channel reaches.
                c.type.cto_kelvin_min = std::clamp(warm, 1000.0f, 10000.0f);
                r.from = hot > warm ? (hot - f.physical_from) / (hot - warm) : 0.0f;
                r.to = hot > warm ? (hot - f.physical_to) / (hot - warm) : 1.0f;
            } else {
                r.from = std::clamp(f.physical_from, 0.0f, 1.0f);
                r.to = std::clamp(f.physical_to, 0.0f, 1.0f);
            }
            add(r);
        } else if (a == Attribute::Gobo1 || a == Attribute::Gobo2 || a == Attribute::Color1 || a == Attribute::Prism1) {
            const std::string prefix = main;  // "Gobo1": Gobo1, Gobo1SelectShake, Gobo1WheelSpin, ...
            const bool spin = fa == prefix + "WheelSpin" || fa == prefix + "SelectSpin";
            const bool shake = fa == prefix + "SelectShake" || fa == prefix + "WheelShake";
            const bool select = fa == prefix || (a == Attribute::Prism1 && starts_with(fa, "Prism1Select"));
            if (spin && fa == prefix + "WheelSpin") {
                r.kind = RangeKind::spin;
                r.from = std::clamp(f.physical_from / kDegPerSecondPerRpm, -1000.0f, 1000.0f);
                r.to = std::clamp(f.physical_to / kDegPerSecondPerRpm, -1000.0f, 1000.0f);
                if (a != Attribute::Prism1) add(r);
                continue;
            }
            if (!select && !shake) {
                c.losses.add("channel functions not modelled", fa);
                continue;
            }
            PREVIS_TRY(set_spans, sets());
            const Wheel* wheel = selected_wheel(c.type, a);
            const auto numbered = c.numbering.find(f.node.attribute("Wheel").as_string());
            const WheelNumbering numbering = numbered != c.numbering.end() ? numbered->second : WheelNumbering{};
            const bool zero_based = wheel && numbered_from_zero(f.node, numbering.gdtf_slots);
            for (const Span& s : set_spans) {
                DmxRange sr;
                sr.dmx_from = held(s.dmx_from);
                sr.dmx_to = held(s.dmx_to);
                std::optional<int> slot;
                if (a == Attribute::Prism1 && !f.node.attribute("Wheel")) {
                    slot = prism_slot_from_name(c.type, s.node.attribute("Name").as_string(), c.losses);
                    wheel = selected_wheel(c.type, a);
                } else if (wheel) {
                    slot = slot_of(s.node, zero_based, numbering, int(wheel->slots.size()));
                }
                if (!slot) {
                    // A set between named ones (an unnamed in-between value) selects what the one
                    // before it does.
                    if (!channel.ranges.empty() && channel.ranges.back().dmx_to + 1 == sr.dmx_from &&
                        std::string_view(s.node.attribute("Name").as_string()).empty()) {
                        channel.ranges.back().dmx_to = sr.dmx_to;
                    } else if (wheel) {
                        c.losses.add("channel sets naming no slot of their wheel",
                                     s.node.attribute("Name").as_string());
                    }
                    continue;
                }
                sr.slot = *slot;
                if (shake) {
                    sr.kind = RangeKind::shake;
                    const bool hz = s.has_physical && s.physical_to > 0.0f && s.physical_to <= 100.0f &&
                                    s.physical_from >= 0.0f && s.physical_from != s.physical_to;
                    sr.from = hz ? s.physical_from : 1.0f;
                    sr.to = hz ? s.physical_to : 8.0f;
                } else {
                    sr.kind = RangeKind::slot;
                }
                add(sr);
            }
            if (!wheel) c.losses.add("wheel channels without a wheel", fa);
        } else if (a == Attribute::Gobo1PosRotate || a == Attribute::Gobo2PosRotate ||
                   a == Attribute::Prism1PosRotate) {
            const std::string_view index = position_attribute(a);
            if (fa == index) {
                r.kind = RangeKind::linear;
                r.from = std::clamp(f.physical_from, -720.0f, 720.0f);
                r.to = std::clamp(f.physical_to, -720.0f, 720.0f);
            } else if (fa == main) {
                r.kind = RangeKind::spin;
                r.from = std::clamp(f.physical_from / kDegPerSecondPerRpm, -1000.0f, 1000.0f);
                r.to = std::clamp(f.physical_to / kDegPerSecondPerRpm, -1000.0f, 1000.0f);
            } else {
                c.losses.add("channel functions not modelled", fa);
                continue;
            }
            add(r);
        } else if (a == Attribute::Shutter1) {
            if (fa == "Shutter1") {
                PREVIS_TRY(set_spans, sets());
                // Open or closed by the physical value (0 is closed), per set where the sets say.
                const auto kind_of = [](float v) { return v > 0.0f ? RangeKind::open : RangeKind::closed; };
                bool any = false;
                for (const Span& s : set_spans)
                    if (s.has_physical) {
                        add({held(s.dmx_from), held(s.dmx_to), kind_of(std::max(s.physical_from, s.physical_to)), 0, 0,
                             0});
                        any = true;
                    }
                if (!any) {
                    r.kind = kind_of(std::max(f.physical_from, f.physical_to));
                    r.from = r.to = 0.0f;
                    add(r);
                }
            } else if (starts_with(fa, "Shutter1Strobe")) {
                r.kind = RangeKind::strobe;
                const float lo = std::min(f.physical_from, f.physical_to),
                            hi = std::max(f.physical_from, f.physical_to);
                const bool hz = hi > 0.0f && hi <= 100.0f && lo >= 0.0f;
                r.from = hz ? std::clamp(f.physical_from, 0.0f, 100.0f) : 1.0f;
                r.to = hz ? std::clamp(f.physical_to, 0.0f, 100.0f) : 20.0f;
                add(r);
                if (fa != "Shutter1Strobe") c.losses.add("strobe effects shown as plain strobe", fa);
            } else {
                c.losses.add("channel functions not modelled", fa);
            }
        }
    }
    std::sort(channel.ranges.begin(), channel.ranges.end(),
              [](const DmxRange& x, const DmxRange& y) { return x.dmx_from < y.dmx_from; });
    // Overlaps cannot come from spans; trim defensively so that decode()'s invariant holds.
    for (std::size_t i = 1; i < channel.ranges.size(); ++i)
        if (channel.ranges[i].dmx_from <= channel.ranges[i - 1].dmx_to)
            channel.ranges[i - 1].dmx_to = channel.ranges[i].dmx_from - 1;
    std::erase_if(channel.ranges, [](const DmxRange& x) { return x.dmx_from > x.dmx_to; });
    return {};
}

// The channel's default: DMXChannel's Default (GDTF 1.0), else the Default of the channel
// function its InitialFunction names (1.1 and later), else 0.
Result<std::uint32_t> channel_default(const ReadContext& c, const pugi::xml_node& channel, int bytes) {
    pugi::xml_node holder = channel;
    if (!channel.attribute("Default")) {
        holder = pugi::xml_node();
        const std::string initial = channel.attribute("InitialFunction").as_string();
        const std::string function =
            initial.substr(initial.rfind('.') == std::string::npos ? 0 : initial.rfind('.') + 1);
        for (pugi::xml_node logical : channel.children("LogicalChannel"))
            for (pugi::xml_node f : logical.children("ChannelFunction"))
                if (!holder && (function.empty() || function == f.attribute("Name").as_string())) holder = f;
        if (!holder || !holder.attribute("Default")) return 0u;
    }
    const std::string text = holder.attribute("Default").as_string();
    const auto v = parse_dmx_value(text, bytes);
    if (!v) return c.xml.fail(holder, "Default: expected a DMX value such as 128/1, got \"" + excerpt(text, 40) + "\"");
    return bytes == 3 ? *v >> 8 : *v;
}

// "1,2" -> {1, 2}; "None" or empty: no DMX (a virtual channel).
Result<std::vector<int>> offsets(const ReadContext& c, const pugi::xml_node& channel) {
    const std::string text = channel.attribute("Offset").as_string();
    std::vector<int> out;
    if (text.empty() || text == "None") return out;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string part = text.substr(at, comma - at);
        char* end = nullptr;
        const long v = std::strtol(part.c_str(), &end, 10);
        if (part.empty() || *end != '\0' || v < 1 || v > kSlotsPerUniverse)
            return c.xml.fail(channel,
                              "Offset: expected DMX offsets 1..512 such as \"1,2\", got \"" + excerpt(text, 40) + "\"");
        out.push_back(int(v));
        at = comma + 1;
    }
    if (out.size() > 4) return c.xml.fail(channel, "Offset: more than 4 bytes in \"" + excerpt(text, 40) + "\"");
    return out;
}

Result<DmxMode> read_mode(ReadContext& c, const pugi::xml_node& mode) {
    DmxMode out;
    out.name = mode.attribute("Name").as_string();
    if (out.name.empty()) return c.xml.fail(mode, "a DMX mode needs a Name");
    for (pugi::xml_node channel : mode.child("DMXChannels").children("DMXChannel")) {
        PREVIS_TRY(bytes_at, offsets(c, channel));
        if (bytes_at.empty()) {
            // A virtual Pan or Tilt (no DMX): how far a fixture focused by hand turns.
            const pugi::xml_node logical = channel.child("LogicalChannel");
            const auto a = channel_attribute(attribute_of(logical));
            const pugi::xml_node f = logical.child("ChannelFunction");
            if (a && (*a == Attribute::Pan || *a == Attribute::Tilt) && f) {
                PREVIS_TRY(from, c.xml.number(f, "PhysicalFrom", 0.0f, Range::closed(-1e4f, 1e4f)));
                PREVIS_TRY(to, c.xml.number(f, "PhysicalTo", 0.0f, Range::closed(-1e4f, 1e4f)));
                c.virtual_travel[*a] = glm::vec2(std::min(from, to), std::max(from, to));
            } else {
                c.losses.add("virtual channels (no DMX offset)", attribute_of(logical));
            }
            continue;
        }
        if (channel.attribute("DMXBreak").as_int(1) != 1) {
            c.losses.add("channels on further DMX breaks",
                         channel.child("LogicalChannel").attribute("Attribute").as_string());
            continue;
        }
        const std::vector<CellChannel> targets =
            channel_cells(c, channel.attribute("Geometry").as_string(), channel.attribute("DMXBreak").as_int(1));
        const int last_byte = *std::max_element(bytes_at.begin(), bytes_at.end());
        for (const CellChannel& t : targets) {
            if (last_byte + t.shift > kSlotsPerUniverse)
                return c.xml.fail(channel, "Offset: " + std::to_string(last_byte) +
                                               " past slot 512 with its Break's offset " + std::to_string(t.shift + 1));
            out.footprint = std::max(out.footprint, last_byte + t.shift);
        }
        const pugi::xml_node logical = channel.child("LogicalChannel");
        const std::string gdtf_attribute = attribute_of(logical);
        if (logical.next_sibling("LogicalChannel"))
            c.losses.add("further logical channels of a DMX channel", gdtf_attribute);
        const std::optional<Attribute> a = channel_attribute(gdtf_attribute);
        if (!a) {
            c.losses.add("channels not modelled", gdtf_attribute.empty() ? "(no attribute)" : gdtf_attribute);
            continue;
        }
        // A cell has its own level and colour; its other channels (a pixel's own pan) are not
        // modelled: the first drives the whole fixture.
        const bool per_cell = cell_attribute(*a);
        const auto taken = [&](std::optional<int> cell) {
            return std::any_of(out.channels.begin(), out.channels.end(),
                               [&](const DmxChannel& d) { return d.attribute == *a && d.cell == cell; });
        };
        if (!per_cell && targets.front().cell)
            c.losses.add("per-cell channels drawn for the whole fixture", gdtf_attribute);
        if (taken(per_cell ? targets.front().cell : std::nullopt)) {
            c.losses.add("channels of further geometries (the first kept)", gdtf_attribute);
            continue;
        }
        const int bytes = int(std::min<std::size_t>(bytes_at.size(), 3));
        if (bytes_at.size() > 3) c.losses.add("channels of more than 24 bits (read at 16)", gdtf_attribute);
        if (bytes == 3) c.losses.add("24-bit channels (read at 16 bits)", gdtf_attribute);
        DmxChannel d;
        d.attribute = *a;
        d.coarse = bytes_at[0] - 1;
        if (bytes >= 2) d.fine = bytes_at[1] - 1;
        PREVIS_TRY(home, channel_default(c, channel, bytes));
        d.default_value = std::min(home, d.max_value());
        PREVIS_CHECK(read_functions(c, logical, *a, bytes, d));
        if (d.ranges.empty()) {
            c.losses.add("channels with no function previs can show", gdtf_attribute);
            continue;
        }
        // A fixture a look lights must not stay dark behind a shutter its file rests closed.
        if (d.attribute == Attribute::Shutter1) {
            const auto closed = [&](std::uint32_t v) {
                for (const DmxRange& r : d.ranges)
                    if (v >= r.dmx_from && v <= r.dmx_to) return r.kind != RangeKind::open;
                return true;
            };
            if (closed(d.default_value))
                for (const DmxRange& r : d.ranges)
                    if (r.kind == RangeKind::open) {
                        d.default_value = r.dmx_from;
                        break;
                    }
        }
        for (const CellChannel& t : per_cell ? targets : std::vector<CellChannel>{targets.front()}) {
            if (per_cell && taken(t.cell)) continue;
            DmxChannel instance = d;
            if (per_cell) instance.cell = t.cell;
            instance.coarse += t.shift;
            if (instance.fine) *instance.fine += t.shift;
            out.channels.push_back(std::move(instance));
        }
    }
    std::sort(out.channels.begin(), out.channels.end(),
              [](const DmxChannel& x, const DmxChannel& y) { return x.coarse < y.coarse; });
    return out;
}

// Why a mode read without error still cannot be patched, or nullopt where it can: a mode with no
// DMX channel takes no slot (an ADJ Mega TriPar Profile Plus ships a "9 CH" mode so), and two
// channels on one slot would decode one slot twice.
std::optional<std::string> why_unusable(const DmxMode& mode) {
    if (mode.footprint == 0) return "no DMX channel";
    for (std::size_t i = 0; i < mode.channels.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const auto slots = [](const DmxChannel& d) { return std::vector<int>{d.coarse, d.fine.value_or(-1)}; };
            for (int s : slots(mode.channels[i]))
                for (int t : slots(mode.channels[j]))
                    if (s >= 0 && s == t)
                        return "slot " + std::to_string(s + 1) + " used by two channels, " +
                               std::string(attribute_name(mode.channels[j].attribute)) + " and " +
                               std::string(attribute_name(mode.channels[i].attribute));
        }
    return std::nullopt;
}

// Pan and tilt travel and the zoom range as the channels give them; ranges re-centred on 0 where
// a file gives 0..540 (previs's pan and tilt are centred).
void physical_from_channels(FixtureType& type, Losses& losses, const std::map<Attribute, glm::vec2>& virtual_travel) {
    std::optional<glm::vec2> pan, tilt, zoom;
    for (const auto& [a, span] : virtual_travel) (a == Attribute::Pan ? pan : tilt) = span;
    for (const DmxMode& m : type.modes)
        for (const DmxChannel& ch : m.channels)
            for (const DmxRange& r : ch.ranges) {
                if (r.kind != RangeKind::linear) continue;
                auto& span = ch.attribute == Attribute::Pan ? pan : ch.attribute == Attribute::Tilt ? tilt : zoom;
                if (ch.attribute != Attribute::Pan && ch.attribute != Attribute::Tilt &&
                    ch.attribute != Attribute::Zoom)
                    continue;
                const glm::vec2 v(std::min(r.from, r.to), std::max(r.from, r.to));
                span = span ? glm::vec2(std::min(span->x, v.x), std::max(span->y, v.y)) : v;
            }
    const auto centre = [&](Attribute a, const std::optional<glm::vec2>& span, float& range_deg, float limit) {
        if (!span) {
            range_deg = 0.0f;
            return;
        }
        const float mid = 0.5f * (span->x + span->y);
        range_deg = std::min(span->y - span->x, limit);
        if (std::abs(mid) > 1e-3f) losses.add("travel re-centred on 0", std::string(attribute_name(a)));
        for (DmxMode& m : type.modes)
            for (DmxChannel& ch : m.channels)
                if (ch.attribute == a)
                    for (DmxRange& r : ch.ranges)
                        if (r.kind == RangeKind::linear) {
                            r.from = std::clamp(r.from - mid, -0.5f * range_deg, 0.5f * range_deg);
                            r.to = std::clamp(r.to - mid, -0.5f * range_deg, 0.5f * range_deg);
                        }
    };
    centre(Attribute::Pan, pan, type.pan_range_deg, 720.0f);
    centre(Attribute::Tilt, tilt, type.tilt_range_deg, 360.0f);
    if (zoom) {
        // The Zoom's physical values are beam angles; the field keeps the Beam's ratio to them.
        const float lo = std::clamp(zoom->x, 0.1f, 179.0f), hi = std::clamp(zoom->y, 0.1f, 179.0f);
        type.zoom_min_deg = lo;
        type.zoom_max_deg = std::max(lo, hi);
        for (DmxMode& m : type.modes)
            for (DmxChannel& ch : m.channels)
                if (ch.attribute == Attribute::Zoom)
                    for (DmxRange& r : ch.ranges) {
                        r.from = std::clamp(r.from, type.zoom_min_deg, type.zoom_max_deg);
                        r.to = std::clamp(r.to, type.zoom_min_deg, type.zoom_max_deg);
                    }
    }
}

}  // namespace

std::vector<CellChannel> channel_cells(const ReadContext& c, const std::string& geometry, int dmx_break) {
    const auto has = [&](const std::vector<std::string>& names) {
        return std::find(names.begin(), names.end(), geometry) != names.end();
    };
    // A referenced geometry's channel: one instance a reference, moved by its Break's offset.
    std::vector<CellChannel> out;
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
        const CellGeometry& cell = c.cells[k];
        if (cell.referenced.empty() || !has(cell.referenced_names)) continue;
        const auto offset = cell.breaks.find(dmx_break);
        out.push_back({int(k), offset == cell.breaks.end() ? 0 : offset->second - 1});
    }
    if (!out.empty()) return out;
    std::optional<int> only;
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
        if (!has(c.cells[k].path)) continue;
        if (only) return {CellChannel{}};  // shared by several cells: the whole fixture's
        only = int(k);
    }
    return {CellChannel{only, 0}};
}

std::optional<Attribute> channel_attribute(std::string_view a) {
    if (a == "Gobo1Pos") return Attribute::Gobo1PosRotate;
    if (a == "Gobo2Pos") return Attribute::Gobo2PosRotate;
    if (a == "Prism1Pos") return Attribute::Prism1PosRotate;
    if (a == "Haze") return Attribute::Haze1;
    if (a == "Fan") return Attribute::Fan1;
    return parse_attribute(a);
}

std::map<std::string, WheelRole> wheel_roles(const pugi::xml_node& fixture_type) {
    std::map<std::string, WheelRole> roles;
    for (pugi::xml_node mode : fixture_type.child("DMXModes").children("DMXMode"))
        for (pugi::xml_node channel : mode.child("DMXChannels").children("DMXChannel"))
            for (pugi::xml_node logical : channel.children("LogicalChannel")) {
                const auto a = channel_attribute(attribute_of(logical));
                if (!a) continue;
                std::optional<WheelRole> role;
                if (*a == Attribute::Color1) role = WheelRole::color;
                if (*a == Attribute::Gobo1) role = WheelRole::gobo1;
                if (*a == Attribute::Gobo2) role = WheelRole::gobo2;
                if (*a == Attribute::Prism1) role = WheelRole::prism;
                if (!role) continue;
                for (pugi::xml_node f : logical.children("ChannelFunction"))
                    if (const char* wheel = f.attribute("Wheel").as_string(); *wheel) roles.emplace(wheel, *role);
            }
    return roles;
}

Result<void> read_modes(ReadContext& c, const pugi::xml_node& fixture_type) {
    // One unusable mode costs that mode, not the fixture: the others patch as the file says.
    std::vector<std::string> unusable;
    for (pugi::xml_node mode : fixture_type.child("DMXModes").children("DMXMode")) {
        if (c.type.modes.size() >= 64) {
            c.losses.add("DMX modes past the 64th", mode.attribute("Name").as_string());
            continue;
        }
        PREVIS_TRY(m, read_mode(c, mode));
        if (const auto why = why_unusable(m)) {
            c.losses.add("DMX modes previs cannot patch (left out)", m.name + ": " + *why);
            unusable.push_back(in_quotes(m.name) + " (" + *why + ")");
            continue;
        }
        if (c.type.find_mode(m.name)) {
            c.losses.add("DMX modes with a repeated name (the first kept)", m.name);
            continue;
        }
        c.type.modes.push_back(std::move(m));
    }
    if (c.type.modes.empty() && unusable.empty()) return c.xml.fail(fixture_type, "no <DMXMode>");
    if (c.type.modes.empty()) {
        std::string modes;
        for (const std::string& u : unusable) modes += (modes.empty() ? "" : ", ") + u;
        return c.xml.fail(fixture_type, "no DMX mode previs can patch: " + modes);
    }
    physical_from_channels(c.type, c.losses, c.virtual_travel);
    return {};
}

}  // namespace previs::io::gdtf
