// GDTF files of previs's own fixture types, for MVR exports: the description.xml a GDTF reader
// (this one, and the field's) reads back into the same type: names, the body's size as base,
// yoke and head models, the beam, the wheels with their gobo images, and every DMX mode with a
// channel function per range (gaps as functions of no feature, a dimmer curve as linear pieces).
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <sstream>

#include "gdtf_common.hpp"
#include "input.hpp"
#include "previs/core/image.hpp"
#include "previs/core/param.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/image_file.hpp"
#include "zip_archive.hpp"

namespace previs::io {

namespace {

using gdtf::cie_color_text;
using gdtf::dmx_value_text;
using gdtf::matrix_text;

std::string number(double v) {
    std::ostringstream out;
    out.precision(9);
    out << v;
    return out.str();
}

// The GDTF logical channel of a previs channel (Gobo1PosRotate holds Gobo1Pos's index too).
std::string logical_attribute(Attribute a) {
    switch (a) {
        case Attribute::Gobo1PosRotate: return "Gobo1Pos";
        case Attribute::Gobo2PosRotate: return "Gobo2Pos";
        case Attribute::Prism1PosRotate: return "Prism1Pos";
        default: return std::string(attribute_name(a));
    }
}

// The GDTF attribute of one range's function.
std::string function_attribute(Attribute a, RangeKind kind) {
    const std::string main(attribute_name(a));
    switch (kind) {
        case RangeKind::spin:
            if (a == Attribute::Gobo1PosRotate || a == Attribute::Gobo2PosRotate || a == Attribute::Prism1PosRotate)
                return main;
            return main + "WheelSpin";
        case RangeKind::shake: return main + "SelectShake";
        case RangeKind::strobe: return "Shutter1Strobe";
        case RangeKind::linear:
            return a == Attribute::Gobo1PosRotate || a == Attribute::Gobo2PosRotate || a == Attribute::Prism1PosRotate
                       ? logical_attribute(a)
                       : main;
        default: return main;
    }
}

std::string wheel_name(const Wheel& w, const char* fallback) { return w.name.empty() ? fallback : w.name; }

Result<std::string> png_of(const Image& image, const std::string& label) {
    DisplayImage display(image.width, image.height, 3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                display.pixels[(std::size_t(y) * image.width + x) * 3 + c] =
                    srgb_byte(image.at(x, y, std::min(c, image.channels - 1)));
    PREVIS_TRY(bytes, encode_image(label + ".png", display));
    return std::string(bytes.begin(), bytes.end());
}

// The image a slot names, as a file in wheels/: "gobo_3", unique in the archive.
struct WheelImages {
    std::vector<std::pair<std::string, const Image*>> files;  // media name, image
    std::string media_for(const std::string& gobo, const Image* image) {
        for (std::size_t i = 0; i < files.size(); ++i)
            if (files[i].second == image) return files[i].first;
        // Named after the image where its name is plain ("star"), else numbered.
        const bool plain = !gobo.empty() && gobo.find_first_of("/.\\ ") == std::string::npos;
        files.push_back({plain ? gobo : "gobo_" + std::to_string(files.size() + 1), image});
        return files.back().first;
    }
};

Result<void> write_wheel(pugi::xml_node wheels, const Wheel& wheel, const char* fallback, bool gobos,
                         const FixtureType& type, std::span<const Gobo> show_gobos, WheelImages& images,
                         const std::string& label) {
    pugi::xml_node w = wheels.append_child("Wheel");
    w.append_attribute("Name") = wheel_name(wheel, fallback).c_str();
    for (const WheelSlot& s : wheel.slots) {
        pugi::xml_node slot = w.append_child("Slot");
        slot.append_attribute("Name") = s.name.c_str();
        slot.append_attribute("Color") = cie_color_text(s.color).c_str();
        if (gobos && !s.gobo.empty()) {
            const Gobo* g = type.find_gobo_image(s.gobo);
            if (!g)
                for (const Gobo& candidate : show_gobos)
                    if (candidate.name == s.gobo) g = &candidate;
            if (!g) return fail(label + ": cannot write gobo " + excerpt(s.gobo, 80) + ": no image of that name");
            slot.append_attribute("MediaFileName") = images.media_for(s.gobo, &g->image).c_str();
        }
        for (int k = 0; k < s.facets; ++k) {
            // Facets around a circle or in a row, half the aperture out.
            glm::vec2 offset =
                s.linear_prism
                    ? glm::vec2(float(k) - 0.5f * float(s.facets - 1), 0.0f) * 0.3f
                    : 0.5f * glm::vec2(std::cos(2.0f * std::numbers::pi_v<float> * float(k) / float(s.facets)),
                                       std::sin(2.0f * std::numbers::pi_v<float> * float(k) / float(s.facets)));
            pugi::xml_node facet = slot.append_child("Facet");
            facet.append_attribute("Color") = "0.312700,0.329000,100.000000";
            facet.append_attribute("Rotation") =
                ("{1,0," + number(offset.x) + "}{0,1," + number(offset.y) + "}{0,0,1}").c_str();
        }
    }
    return {};
}

// A dimmer curve as linear pieces: decode() of the GDTF reads the channel's output directly.
float curve(DimmerCurve c, float x) {
    switch (c) {
        case DimmerCurve::linear: return x;
        case DimmerCurve::square: return x * x;
        case DimmerCurve::s_curve: return x * x * (3.0f - 2.0f * x);
    }
    return x;
}

void write_function(pugi::xml_node logical, const std::string& attribute, std::uint32_t dmx_from, int bytes, float from,
                    float to, const std::string& name, const char* wheel = nullptr) {
    pugi::xml_node f = logical.append_child("ChannelFunction");
    f.append_attribute("Name") = name.c_str();
    f.append_attribute("Attribute") = attribute.c_str();
    f.append_attribute("DMXFrom") = dmx_value_text(dmx_from, bytes).c_str();
    f.append_attribute("PhysicalFrom") = number(from).c_str();
    f.append_attribute("PhysicalTo") = number(to).c_str();
    if (wheel) f.append_attribute("Wheel") = wheel;
}

void write_channel(pugi::xml_node channels, const FixtureType& type, const DmxChannel& c) {
    const int bytes = c.fine ? 2 : 1;
    const std::string logical_name = logical_attribute(c.attribute);
    pugi::xml_node ch = channels.append_child("DMXChannel");
    ch.append_attribute("DMXBreak") = "1";
    ch.append_attribute("Offset") =
        (std::to_string(c.coarse + 1) + (c.fine ? "," + std::to_string(*c.fine + 1) : "")).c_str();
    ch.append_attribute("Geometry") = c.attribute == Attribute::Pan    ? "Yoke"
                                      : c.attribute == Attribute::Tilt ? "Head"
                                                                       : "Beam";
    pugi::xml_node logical = ch.append_child("LogicalChannel");
    logical.append_attribute("Attribute") = logical_name.c_str();

    std::vector<pugi::xml_node> functions;
    std::string initial;
    std::uint32_t next = 0;
    int n = 0;
    const auto fname = [&] { return "F" + std::to_string(++n); };
    const auto note_default = [&](std::uint32_t from, std::uint32_t to, const std::string& name) {
        if (c.default_value >= from && c.default_value <= to) initial = name;
    };
    for (const DmxRange& r : c.ranges) {
        if (r.dmx_from > next) {  // a gap: values previs gives no meaning
            const std::string name = fname();
            write_function(logical, "NoFeature", next, bytes, 0, 0, name);
            note_default(next, r.dmx_from - 1, name);
        }
        const Wheel* wheel = selected_wheel(type, c.attribute);
        const std::string wheel_text = wheel ? wheel_name(*wheel, "Wheel") : "";
        if (c.attribute == Attribute::Dimmer && r.kind == RangeKind::linear &&
            type.dimmer_curve != DimmerCurve::linear) {
            const double span = double(r.dmx_to) - double(r.dmx_from) + 1.0;
            const int pieces = int(std::min(16.0, span));
            const auto level = [&](std::uint32_t v) {
                const double t = r.dmx_to > r.dmx_from ? double(v - r.dmx_from) / double(r.dmx_to - r.dmx_from) : 0.0;
                return curve(type.dimmer_curve, float(r.from + (r.to - r.from) * t));
            };
            for (int k = 0; k < pieces; ++k) {
                const auto a = std::uint32_t(double(r.dmx_from) + span * k / pieces);
                const auto b = std::uint32_t(double(r.dmx_from) + span * (k + 1) / pieces) - 1;
                const std::string name = fname();
                write_function(logical, "Dimmer", a, bytes, level(a), level(b), name);
                note_default(a, b, name);
            }
        } else if (r.kind == RangeKind::slot || r.kind == RangeKind::shake) {
            const std::string name = fname();
            const std::string attribute = function_attribute(c.attribute, r.kind);
            write_function(logical, attribute, r.dmx_from, bytes, r.kind == RangeKind::shake ? r.from : 0,
                           r.kind == RangeKind::shake ? r.to : 0, name, wheel ? wheel_text.c_str() : nullptr);
            pugi::xml_node set = logical.last_child().append_child("ChannelSet");
            set.append_attribute("Name") = wheel && std::size_t(r.slot) < wheel->slots.size()
                                               ? wheel->slots[std::size_t(r.slot)].name.c_str()
                                               : "";
            set.append_attribute("DMXFrom") = dmx_value_text(r.dmx_from, bytes).c_str();
            if (r.kind == RangeKind::shake) {
                set.append_attribute("PhysicalFrom") = number(r.from).c_str();
                set.append_attribute("PhysicalTo") = number(r.to).c_str();
            }
            set.append_attribute("WheelSlotIndex") = r.slot + 1;  // the first GDTF slot is previs's 0
            note_default(r.dmx_from, r.dmx_to, name);
        } else {
            float from = r.from, to = r.to;
            if (r.kind == RangeKind::spin) from *= 6.0f, to *= 6.0f;  // rpm -> degrees a second
            if (r.kind == RangeKind::open) from = to = 1.0f;
            if (r.kind == RangeKind::closed) from = to = 0.0f;
            if (c.attribute == Attribute::CTO && r.kind == RangeKind::linear) {
                // In kelvin, as real files give it: none at 6500 K, full at the type's warmest.
                const auto kelvin = [&](float level) { return 6500.0f - level * (6500.0f - type.cto_kelvin_min); };
                from = kelvin(r.from);
                to = kelvin(r.to);
            }
            const std::string name = fname();
            write_function(logical, function_attribute(c.attribute, r.kind), r.dmx_from, bytes, from, to, name);
            note_default(r.dmx_from, r.dmx_to, name);
        }
        next = r.dmx_to + 1;
    }
    if (next <= c.max_value() && !c.ranges.empty()) {
        const std::string name = fname();
        write_function(logical, "NoFeature", next, bytes, 0, 0, name);
        note_default(next, c.max_value(), name);
    }
    // The channel's default on the function it lies in (GDTF 1.2: the initial function).
    for (pugi::xml_node f : logical.children("ChannelFunction")) {
        if (initial == f.attribute("Name").as_string()) {
            f.append_attribute("Default") = dmx_value_text(c.default_value, bytes).c_str();
            ch.append_attribute("InitialFunction") = (std::string(ch.attribute("Geometry").as_string()) + "_" +
                                                      logical_name + "." + logical_name + "." + initial)
                                                         .c_str();
        }
    }
}

glm::mat4 at_height(float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, z)); }

}  // namespace

Result<std::string> gdtf_bytes(const FixtureType& type, std::span<const Gobo> gobos, const std::string& label) {
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "UTF-8";
    pugi::xml_node root = doc.append_child("GDTF");
    root.append_attribute("DataVersion") = "1.2";
    pugi::xml_node ft = root.append_child("FixtureType");
    ft.append_attribute("Name") = type.name.c_str();
    ft.append_attribute("ShortName") = type.name.c_str();
    ft.append_attribute("LongName") = type.name.c_str();
    ft.append_attribute("Manufacturer") = type.manufacturer.c_str();
    ft.append_attribute("Description") = "Written by previs from its own fixture type";
    ft.append_attribute("FixtureTypeID") = "00000000-0000-0000-0000-000000000000";
    ft.append_attribute("Thumbnail") = "";

    // The attributes the modes use.
    pugi::xml_node attributes = ft.append_child("AttributeDefinitions").append_child("Attributes");
    std::vector<std::string> named;
    const auto define = [&](const std::string& a) {
        if (std::find(named.begin(), named.end(), a) != named.end()) return;
        named.push_back(a);
        pugi::xml_node n = attributes.append_child("Attribute");
        n.append_attribute("Name") = a.c_str();
        n.append_attribute("Pretty") = a.c_str();
    };
    for (const DmxMode& m : type.modes)
        for (const DmxChannel& c : m.channels) {
            define(logical_attribute(c.attribute));
            for (const DmxRange& r : c.ranges) define(function_attribute(c.attribute, r.kind));
        }
    define("NoFeature");

    WheelImages images;
    pugi::xml_node wheels = ft.append_child("Wheels");
    if (type.color_wheel)
        PREVIS_CHECK(write_wheel(wheels, *type.color_wheel, "Color1", false, type, gobos, images, label));
    for (std::size_t i = 0; i < type.gobo_wheels.size(); ++i)
        PREVIS_CHECK(
            write_wheel(wheels, type.gobo_wheels[i], i == 0 ? "Gobo1" : "Gobo2", true, type, gobos, images, label));
    if (type.prism_wheel)
        PREVIS_CHECK(write_wheel(wheels, *type.prism_wheel, "Prism1", false, type, gobos, images, label));

    // The body as base, yoke and head of the type's size (the reader gives the size back).
    const glm::vec3 size = type.body_size;
    pugi::xml_node models = ft.append_child("Models");
    const auto model = [&](const char* name, const char* primitive, float height) {
        pugi::xml_node m = models.append_child("Model");
        m.append_attribute("Name") = name;
        m.append_attribute("Length") = number(size.x).c_str();
        m.append_attribute("Width") = number(size.y).c_str();
        m.append_attribute("Height") = number(height).c_str();
        m.append_attribute("PrimitiveType") = primitive;
    };
    model("Base", "Base", 0.15f * size.z);
    model("Yoke", "Yoke", 0.4f * size.z);
    model("Head", "Head", 0.9f * size.z);
    pugi::xml_node geometries = ft.append_child("Geometries");
    pugi::xml_node base = geometries.append_child("Geometry");
    base.append_attribute("Name") = "Base";
    base.append_attribute("Model") = "Base";
    base.append_attribute("Position") = matrix_text(glm::mat4(1.0f)).c_str();
    pugi::xml_node yoke = base.append_child("Axis");
    yoke.append_attribute("Name") = "Yoke";
    yoke.append_attribute("Model") = "Yoke";
    yoke.append_attribute("Position") = matrix_text(at_height(-0.15f * size.z)).c_str();
    pugi::xml_node head = yoke.append_child("Axis");
    head.append_attribute("Name") = "Head";
    head.append_attribute("Model") = "Head";
    head.append_attribute("Position") = matrix_text(at_height(-0.4f * size.z)).c_str();
    if (type.luminous_flux_lm > 0.0f) {
        // The angles at the widest zoom (a Zoom channel's range gives the others, read back with
        // this ratio of field to beam).
        const float field = type.zoom_max_deg * type.field_to_beam_wide;
        const float beam = type.zoom_max_deg;
        pugi::xml_node b = head.append_child("Beam");
        b.append_attribute("Name") = "Beam";
        b.append_attribute("Position") = matrix_text(at_height(-0.45f * size.z)).c_str();
        b.append_attribute("BeamAngle") = number(beam).c_str();
        b.append_attribute("FieldAngle") = number(field).c_str();
        b.append_attribute("LuminousFlux") = number(type.luminous_flux_lm).c_str();
        b.append_attribute("BeamRadius") = number(0.3f * std::min(size.x, size.y)).c_str();
        b.append_attribute("BeamType") = "Spot";
    }

    pugi::xml_node modes = ft.append_child("DMXModes");
    for (const DmxMode& m : type.modes) {
        pugi::xml_node mode = modes.append_child("DMXMode");
        mode.append_attribute("Name") = m.name.c_str();
        mode.append_attribute("Geometry") = "Base";
        pugi::xml_node channels = mode.append_child("DMXChannels");
        for (const DmxChannel& c : m.channels) write_channel(channels, type, c);
        // A fixture focused by hand (no Pan or Tilt on DMX) keeps its travel in virtual channels.
        for (const auto& [a, range] :
             {std::pair{Attribute::Pan, type.pan_range_deg}, std::pair{Attribute::Tilt, type.tilt_range_deg}}) {
            const bool on_dmx = std::any_of(m.channels.begin(), m.channels.end(),
                                            [&](const DmxChannel& c) { return c.attribute == a; });
            if (on_dmx || !(range > 0.0f)) continue;
            pugi::xml_node ch = channels.append_child("DMXChannel");
            ch.append_attribute("DMXBreak") = "1";
            ch.append_attribute("Offset") = "None";
            ch.append_attribute("Geometry") = a == Attribute::Pan ? "Yoke" : "Head";
            pugi::xml_node logical = ch.append_child("LogicalChannel");
            logical.append_attribute("Attribute") = std::string(attribute_name(a)).c_str();
            write_function(logical, std::string(attribute_name(a)), 0, 1, -0.5f * range, 0.5f * range, "F1");
        }
        // The footprint's last slot, where no modelled channel is, as a channel of no feature.
        const bool last_used = std::any_of(m.channels.begin(), m.channels.end(), [&](const DmxChannel& c) {
            return c.coarse + 1 == m.footprint || (c.fine && *c.fine + 1 == m.footprint);
        });
        if (!last_used) {
            pugi::xml_node ch = channels.append_child("DMXChannel");
            ch.append_attribute("DMXBreak") = "1";
            ch.append_attribute("Offset") = std::to_string(m.footprint).c_str();
            ch.append_attribute("Geometry") = "Base";
            pugi::xml_node logical = ch.append_child("LogicalChannel");
            logical.append_attribute("Attribute") = "NoFeature";
            write_function(logical, "NoFeature", 0, 1, 0, 0, "F1");
        }
    }

    std::ostringstream xml;
    doc.save(xml, "  ", pugi::format_default, pugi::encoding_utf8);
    std::vector<std::pair<std::string, std::string>> entries{{"description.xml", xml.str()}};
    for (const auto& [media, image] : images.files) {
        PREVIS_TRY(png, png_of(*image, label + ": wheels/" + media));
        entries.push_back({"wheels/" + media + ".png", std::move(png)});
    }
    return zip_bytes(entries, label);
}

}  // namespace previs::io
