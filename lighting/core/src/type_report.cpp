#include "previs/core/type_report.hpp"

#include <algorithm>
#include <cstdio>

#include "previs/core/param.hpp"
#include "previs/core/photometry.hpp"
#include "previs/core/show.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

// At most three decimals, no trailing zeros: 540, 3.8, 0.15, 20000.
std::string number(double v) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f", v);
    std::string s = text;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

// "1 slot", "4 slots".
std::string count(std::size_t n, const std::string& thing) {
    return std::to_string(n) + " " + thing + (n == 1 ? "" : "s");
}

std::string span(float from, float to, const std::string& unit) {
    return from == to ? number(from) + unit : number(from) + " to " + number(to) + unit;
}

// A level's physical span (0..1) in percent.
std::string percent(float from, float to) { return span(100.0f * from, 100.0f * to, " %"); }

// What a linear range of the attribute's channel is, in its unit.
std::string linear_text(Attribute a, float from, float to) {
    switch (a) {
        case Attribute::Pan:
        case Attribute::Tilt:
        case Attribute::Zoom:
        case Attribute::Gobo1PosRotate:
        case Attribute::Gobo2PosRotate:
        case Attribute::Prism1PosRotate: return span(from, to, " degrees");
        case Attribute::CTO: return "CTO " + percent(from, to);
        default: return percent(from, to);
    }
}

std::string slot_text(const Wheel* wheel, int slot) {
    const bool named = wheel && slot >= 0 && std::size_t(slot) < wheel->slots.size();
    return "slot " + std::to_string(slot) + (named ? " " + wheel->slots[std::size_t(slot)].name : "");
}

std::string range_text(const FixtureType& type, const DmxChannel& channel, const DmxRange& r) {
    const Wheel* wheel = selected_wheel(type, channel.attribute);
    switch (r.kind) {
        case RangeKind::linear: return linear_text(channel.attribute, r.from, r.to);
        case RangeKind::slot: return slot_text(wheel, r.slot);
        case RangeKind::spin: return "spin " + span(r.from, r.to, " rpm");
        case RangeKind::shake: return slot_text(wheel, r.slot) + " shaking " + span(r.from, r.to, " Hz");
        case RangeKind::open: return "open";
        case RangeKind::closed: return "closed";
        case RangeKind::strobe: return "strobe " + span(r.from, r.to, " Hz");
    }
    return "";
}

void describe_mode(const FixtureType& type, const DmxMode& mode, std::vector<std::string>& out) {
    out.push_back("mode " + in_quotes(mode.name) + ": " + count(std::size_t(mode.footprint), "slot") + ", " +
                  count(mode.channels.size(), "channel") + " previs drives");
    for (const DmxChannel& c : mode.channels) {
        std::string line = "  slot " + std::to_string(c.coarse + 1);
        if (c.fine) line += " (fine " + std::to_string(*c.fine + 1) + ")";
        line += ": " + std::string(attribute_name(c.attribute)) + ", default " + std::to_string(c.default_value);
        out.push_back(line);
        for (const DmxRange& r : c.ranges)
            out.push_back("    " + std::to_string(r.dmx_from) + "-" + std::to_string(r.dmx_to) + ": " +
                          range_text(type, c, r));
    }
}

void describe_wheel(const char* what, const Wheel& wheel, std::vector<std::string>& out) {
    out.push_back(std::string(what) + " " + in_quotes(wheel.name) + ": " + count(wheel.slots.size(), "slot"));
    for (std::size_t i = 0; i < wheel.slots.size(); ++i) {
        const WheelSlot& s = wheel.slots[i];
        std::string line = "  " + std::to_string(i) + " " + s.name;
        if (!s.gobo.empty()) line += ": gobo " + s.gobo;
        if (s.facets > 0) line += ": " + std::to_string(s.facets) + " facets" + (s.linear_prism ? " in a row" : "");
        if (s.color != glm::vec3(1.0f))
            line += ": colour " + number(s.color.x) + ", " + number(s.color.y) + ", " + number(s.color.z);
        out.push_back(line);
    }
}

}  // namespace

std::vector<std::string> describe_type(const FixtureType& type, const DmxMode* mode) {
    std::vector<std::string> out;
    out.push_back(type.name + " by " + type.manufacturer);
    // The beam and field angles (50 % and 10 % of the peak, photometry.hpp) at the zoom's ends.
    const BeamAngles narrow = zoom_angles(type, type.zoom_min_deg), wide = zoom_angles(type, type.zoom_max_deg);
    out.push_back(type.luminous_flux_lm > 0.0f ? "beam: " + span(narrow.beam_deg, wide.beam_deg, " degrees") +
                                                     ", field " + span(narrow.field_deg, wide.field_deg, " degrees") +
                                                     ", " + number(type.luminous_flux_lm) + " lm"
                                               : "beam: none (the type throws no light)");
    // Each cell's place and direction in the head's frame (hung, the beam down its -Z) and share.
    if (!type.cells.empty()) out.push_back("cells: " + std::to_string(type.cells.size()));
    for (std::size_t k = 0; k < type.cells.size(); ++k) {
        const FixtureCell& cell = type.cells[k];
        const glm::vec3 towards = cell.orientation * glm::vec3(0.0f, 0.0f, -1.0f);
        out.push_back("  cell " + std::to_string(k + 1) + " \"" + cell.name + "\": at " + number(cell.position.x) +
                      ", " + number(cell.position.y) + ", " + number(cell.position.z) + " m, beam towards " +
                      number(towards.x) + ", " + number(towards.y) + ", " + number(towards.z) + ", " +
                      number(100.0 * cell.flux_share) + " % of the flux");
    }
    out.push_back("pan: " + number(type.pan_range_deg) + " degrees at " + number(type.pan_speed_deg_s) +
                  " degrees/s, tilt: " + number(type.tilt_range_deg) + " degrees at " + number(type.tilt_speed_deg_s) +
                  " degrees/s");
    std::string mixing = type.cmy && type.rgb ? "CMY and RGB" : type.cmy ? "CMY" : type.rgb ? "RGB" : "none";
    // The CTO's warmest only where a channel reaches it.
    const bool cto = std::any_of(type.modes.begin(), type.modes.end(), [](const DmxMode& m) {
        return std::any_of(m.channels.begin(), m.channels.end(),
                           [](const DmxChannel& c) { return c.attribute == Attribute::CTO; });
    });
    out.push_back("colour mixing: " + mixing + (cto ? ", full CTO " + number(type.cto_kelvin_min) + " K" : ""));
    if (type.haze_percent > 0.0f) out.push_back("haze: " + number(type.haze_percent) + " % at full output and fan");
    if (type.color_wheel) describe_wheel("colour wheel", *type.color_wheel, out);
    for (std::size_t i = 0; i < type.gobo_wheels.size(); ++i)
        describe_wheel(i == 0 ? "gobo wheel 1" : "gobo wheel 2", type.gobo_wheels[i], out);
    if (type.prism_wheel) describe_wheel("prism wheel", *type.prism_wheel, out);
    std::string modes = "modes (" + std::to_string(type.modes.size()) + "):";
    for (std::size_t i = 0; i < type.modes.size(); ++i)
        modes += (i ? ", " : " ") + in_quotes(type.modes[i].name) + " " +
                 count(std::size_t(type.modes[i].footprint), "slot");
    out.push_back(modes);
    for (const DmxMode& m : type.modes)
        if (!mode || &m == mode) describe_mode(type, m, out);
    if (type.import_losses.empty()) {
        out.push_back("losses: none");
    } else {
        out.push_back("losses (" + std::to_string(type.import_losses.size()) + "):");
        for (const std::string& line : type.import_losses) out.push_back("  " + line);
    }
    return out;
}

std::vector<std::string> import_loss_report(const Show& show, bool verbose) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < show.rig.types.size(); ++i) {
        const std::vector<std::string>& losses = show.rig.types[i].import_losses;
        if (losses.empty()) continue;
        const TypeRef* ref = i < show.type_refs.size() ? &show.type_refs[i] : nullptr;
        std::string line = "type " + in_quotes(ref ? ref->name : show.rig.types[i].name);
        if (ref && !ref->file.empty()) line += " (" + ref->file + ")";
        if (verbose) {
            out.push_back(line + ": " + count(losses.size(), "kind") + " of loss:");
            for (const std::string& loss : losses) out.push_back("  " + loss);
            continue;
        }
        line += ": " + losses.front();
        if (losses.size() > 1) line += "; and " + std::to_string(losses.size() - 1) + " more (--verbose lists them)";
        out.push_back(line);
    }
    return out;
}

}  // namespace previs
