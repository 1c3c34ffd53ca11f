// One QLC+ channel onto one attribute (what it is: qxf_role.cpp): its capabilities as DMX ranges,
// by their presets, else by their resources and words of their text (the older files carry no
// presets), the wheels they fill, and the shutter's rest; everything that fits no rule is a loss.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

#include "input.hpp"
#include "inside_folder.hpp"
#include "previs/io/gobo_file.hpp"
#include "qxf_reader.hpp"

namespace previs::io::qxf {

namespace {

// What QLC+ leaves out and previs needs, assumed and reported.
constexpr glm::vec2 kAssumedStrobeHz{1.0f, 20.0f};
constexpr glm::vec2 kAssumedShakeHz{1.0f, 10.0f};
constexpr glm::vec2 kAssumedSpinRpm{1.0f, 60.0f};
constexpr glm::vec2 kAssumedIndexDeg{0.0f, 360.0f};
constexpr int kAssumedPrismFacets = 3;

// ---------------------------------------------------------------------------------------------
// Numbers in a capability's words: "Rotation (Slow 5rpm to fast 60rpm)", "Position 0 to 540 deg".

// The numbers of `text` that one of `units` follows, directly or through the next number
// ("0 to 540 deg": 0 and 540).
std::vector<float> numbers_before(std::string_view text, std::initializer_list<std::string_view> units) {
    struct Found {
        float value;
        std::size_t start, end;
        bool unit;
    };
    const std::string t = lower(text);
    std::vector<Found> found;
    for (std::size_t i = 0; i < t.size() && found.size() < 8;) {
        if (!std::isdigit(static_cast<unsigned char>(t[i]))) {
            ++i;
            continue;
        }
        float v = 0.0f;
        const auto [end, ec] = std::from_chars(t.data() + i, t.data() + t.size(), v);
        const std::size_t stop = std::size_t(end - t.data());
        std::size_t j = stop;
        while (j < t.size() && t[j] == ' ') ++j;
        bool unit = false;
        for (std::string_view u : units) unit = unit || starts_with(std::string_view(t).substr(j), u);
        if (ec == std::errc() && std::isfinite(v)) found.push_back({v, i, stop, unit});
        i = std::max(stop, i + 1);
    }
    std::vector<float> out;
    for (std::size_t k = 0; k < found.size(); ++k) {
        bool joined = false;
        if (!found[k].unit && k + 1 < found.size() && found[k + 1].unit) {
            std::string between = t.substr(found[k].end, found[k + 1].start - found[k].end);
            std::erase(between, ' ');
            joined = between == "to" || between == "-" || between == "..";
        }
        if (found[k].unit || joined) out.push_back(found[k].value);
    }
    return out;
}

// The span the words give ("1Hz to 10Hz": [1, 10]; "25 Hz": [25, 25]) within `range`, or nullopt.
std::optional<glm::vec2> span_in_words(std::string_view text, std::initializer_list<std::string_view> units, float lo,
                                       float hi) {
    const std::vector<float> n = numbers_before(text, units);
    if (n.empty() || n.size() > 2) return std::nullopt;
    const glm::vec2 span{n.front(), n.back()};
    if (span.x < lo || span.x > hi || span.y < lo || span.y > hi) return std::nullopt;
    return span;
}

std::optional<float> number(std::string_view s) {
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// "#rrggbb" (as QLC+ writes a capability's colour) in linear RGB.
std::optional<glm::vec3> colour(std::string_view hex) {
    if (hex.size() != 7 || hex[0] != '#') return std::nullopt;
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) {
        unsigned v = 0;
        const char* first = hex.data() + 1 + 2 * i;
        const auto [end, ec] = std::from_chars(first, first + 2, v, 16);
        if (ec != std::errc() || end != first + 2) return std::nullopt;
        const float s = float(v) / 255.0f;
        c[i] = s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
    }
    return c;
}

// ---------------------------------------------------------------------------------------------
// Capabilities into ranges

// One channel's mapping under way: its ranges and what it reports.
struct Builder {
    const Channel& channel;
    Losses& losses;
    std::vector<DmxRange> ranges;

    void add(const Capability& k, RangeKind kind, glm::vec2 physical = {0.0f, 1.0f}, int slot = 0) {
        DmxRange r;
        r.dmx_from = std::uint32_t(k.min);
        r.dmx_to = std::uint32_t(k.max);
        r.kind = kind;
        // Slots, open and closed carry no physical span (their from and to stay as a JSON type's).
        if (kind == RangeKind::linear || kind == RangeKind::spin || kind == RangeKind::shake ||
            kind == RangeKind::strobe) {
            r.from = physical.x;
            r.to = physical.y;
        }
        r.slot = slot;
        ranges.push_back(r);
    }
    std::string item(const Capability& k) const { return channel.name + ": " + excerpt(k.text, 40); }
    void lost(const Capability& k) { losses.add("capability not modelled", "capabilities not modelled", item(k)); }
    void assumed(const std::string& item) {
        losses.add("rate not in the file, previs's assumed (strobe 1-20 Hz, shake 1-10 Hz, rotation 1-60 rpm)",
                   "rates not in the file, previs's assumed (strobe 1-20 Hz, shake 1-10 Hz, rotation 1-60 rpm)", item);
    }

    // A rotation: the rpm its words give, else assumed; clockwise unless it says otherwise.
    bool spin(const Capability& k) {
        const std::string t = lower(k.text);
        const bool stop = k.preset == "RotationStop" || (k.preset.empty() && (t == "stop" || has(t, "no rotation")));
        if (stop) {
            add(k, RangeKind::spin, {0.0f, 0.0f});
            return true;
        }
        const bool preset = is_rotation_preset(k.preset);
        const bool words = k.preset.empty() && (has(t, "rotat") || has(t, "spin") || has(t, "scroll"));
        if (!preset && !words) return false;
        const bool ccw = has(k.preset, "CounterClockwise") ||
                         (k.preset.empty() && (has(t, "ccw") || has(t, "counter") || has(t, "anti") || has(t, "left")));
        glm::vec2 rpm = kAssumedSpinRpm;
        if (const auto given = span_in_words(k.text, {"rpm"}, 0.0f, 1000.0f)) {
            rpm = *given;
        } else {
            if (has(k.preset, "FastToSlow") || (k.preset.empty() && has(t, "fast") && t.find("fast") < t.find("slow")))
                rpm = {rpm.y, rpm.x};
            assumed(item(k));
        }
        add(k, RangeKind::spin, ccw ? -rpm : rpm);
        return true;
    }
};

// A continuous attribute over the longest run of capabilities that say nothing else (no preset,
// or only a direction); the other capabilities are losses. No capabilities: the whole channel.
void map_continuous(Builder& b, glm::vec2 span, bool reversed) {
    if (reversed) span = {span.y, span.x};
    const auto& caps = b.channel.capabilities;
    if (caps.empty()) {
        b.ranges.push_back({0, 255, RangeKind::linear, span.x, span.y, 0});
        return;
    }
    const auto plain = [](const Capability& k) {
        return k.preset.empty() || k.preset == "SlowToFast" || k.preset == "FastToSlow" || k.preset == "SmallToBig" ||
               k.preset == "BigToSmall";
    };
    std::size_t best = 0, best_length = 0;
    for (std::size_t i = 0; i < caps.size();) {
        std::size_t j = i;
        while (j < caps.size() && plain(caps[j]) && (j == i || caps[j].min == caps[j - 1].max + 1)) ++j;
        if (j - i > best_length) best = i, best_length = j - i;
        i = std::max(j, i + 1);
    }
    for (std::size_t i = 0; i < caps.size(); ++i)
        if (i < best || i >= best + best_length) b.lost(caps[i]);
    if (best_length == 0) return;
    const Capability& first = caps[best];
    const Capability& last = caps[best + best_length - 1];
    if (first.preset == "FastToSlow" || first.preset == "BigToSmall") span = {span.y, span.x};
    b.ranges.push_back({std::uint32_t(first.min), std::uint32_t(last.max), RangeKind::linear, span.x, span.y, 0});
}

void map_shutter(Builder& b, const Role& role) {
    const auto& caps = b.channel.capabilities;
    if (caps.empty() && role.strobe_only) {
        // A strobe channel: QLC+ says only slow to fast; at 0 it does not strobe.
        b.ranges.push_back({0, 9, RangeKind::open, 0.0f, 1.0f, 0});
        const glm::vec2 hz = role.reversed ? glm::vec2(kAssumedStrobeHz.y, kAssumedStrobeHz.x) : kAssumedStrobeHz;
        b.ranges.push_back({10, 255, RangeKind::strobe, hz.x, hz.y, 0});
        b.assumed(b.channel.name);
        return;
    }
    for (const Capability& k : caps) {
        const std::string t = lower(k.text);
        const std::string& p = k.preset;
        if (p == "ShutterOpen" || (p.empty() && (has(t, "open") || has(t, "no strobe") || has(t, "no function")))) {
            b.add(k, RangeKind::open);
        } else if (p == "ShutterClose" || (p.empty() && (has(t, "close") || has(t, "blackout")))) {
            b.add(k, RangeKind::closed);
        } else if (p == "StrobeFreqRange" || p == "StrobeFrequency") {
            const auto lo = number(k.res1), hi = p == "StrobeFreqRange" ? number(k.res2) : lo;
            if (lo && hi && *lo >= 0 && *lo <= 100 && *hi >= 0 && *hi <= 100) {
                b.add(k, RangeKind::strobe, {*lo, *hi});
            } else {
                b.add(k, RangeKind::strobe, kAssumedStrobeHz);
                b.assumed(b.item(k));
            }
        } else if (p == "StrobeSlowToFast" || p == "StrobeFastToSlow" ||
                   (p.empty() && (has(t, "strobe") || has(t, "flash")) && !has(t, "random") && !has(t, "puls"))) {
            if (const auto hz = span_in_words(k.text, {"hz"}, 0.0f, 100.0f)) {
                b.add(k, RangeKind::strobe, *hz);
            } else {
                const bool down =
                    p == "StrobeFastToSlow" || (p.empty() && has(t, "fast") && t.find("fast") < t.find("slow"));
                b.add(k, RangeKind::strobe,
                      down ? glm::vec2(kAssumedStrobeHz.y, kAssumedStrobeHz.x) : kAssumedStrobeHz);
                b.assumed(b.item(k));
            }
        } else {
            b.lost(k);  // random strobes, pulses, ramps, effects
        }
    }
}

// Finds or adds a wheel slot; its index.
int wheel_slot(Wheel& wheel, const WheelSlot& slot, bool (*same)(const WheelSlot&, const WheelSlot&)) {
    for (std::size_t i = 1; i < wheel.slots.size(); ++i)
        if (same(wheel.slots[i], slot)) return int(i);
    wheel.slots.push_back(slot);
    return int(wheel.slots.size()) - 1;
}

void map_color_wheel(Builder& b, Wheel& wheel) {
    for (const Capability& k : b.channel.capabilities) {
        const std::string t = lower(k.text);
        const auto c1 = colour(k.res1);
        if (k.preset == "ColorDoubleMacro" || (c1 && colour(k.res2))) {
            b.losses.add("split colour (two halves) not modelled", "split colours (two halves) not modelled",
                         b.item(k));
        } else if (c1) {
            if (glm::all(glm::greaterThanEqual(*c1, glm::vec3(0.999f)))) {
                b.add(k, RangeKind::slot, {}, 0);  // white: the open hole
            } else {
                WheelSlot slot;
                slot.name = k.text.empty() ? k.res1 : k.text;
                slot.color = *c1;
                b.add(k, RangeKind::slot, {}, wheel_slot(wheel, slot, [](const WheelSlot& a, const WheelSlot& s) {
                          return a.color == s.color;
                      }));
            }
        } else if (b.spin(k)) {
        } else if (k.preset.empty() && (t == "open" || t == "white" || has(t, "open "))) {
            b.add(k, RangeKind::slot, {}, 0);
        } else {
            b.lost(k);
        }
    }
}

// The image a QLC+ gobo name stands for: the first gobo folder that has it. QLC+ names its gobos
// relative to its gobo folder, so a name that leads out of every folder (an absolute path, "..", a
// link out) is refused rather than read: `refused` is set, and nullopt comes back, as it does for
// an image in no folder.
std::optional<std::filesystem::path> gobo_image(const std::string& res, const Wheels& wheels, bool& refused) {
    std::error_code ec;
    refused = false;
    for (const auto& folder : wheels.gobo_folders) {
        const auto inside = resolve_inside(folder, res, "the gobo folders");
        refused = refused || !inside;
        if (!inside) continue;
        const std::filesystem::path p = std::filesystem::absolute(*inside, ec).lexically_normal();
        if (!ec && std::filesystem::is_regular_file(p, ec)) {
            refused = false;
            return p;
        }
    }
    return std::nullopt;
}

bool is_open_gobo(const std::string& res) { return lower(std::filesystem::path(res).stem().string()) == "open"; }

void map_gobo_wheel(Builder& b, Wheel& wheel, const Wheels& wheels) {
    for (const Capability& k : b.channel.capabilities) {
        const std::string t = lower(k.text);
        const bool shake = k.preset == "GoboShakeMacro" || (k.preset.empty() && has(t, "shak"));
        if (!k.res1.empty() && !colour(k.res1)) {
            if (is_open_gobo(k.res1)) {
                if (shake) b.lost(k);
                else b.add(k, RangeKind::slot, {}, 0);
                continue;
            }
            bool refused = false;
            const auto image = gobo_image(k.res1, wheels, refused);
            if (!image) {
                if (refused)
                    b.losses.add("gobo image named outside the gobo folders, left out",
                                 "gobo images named outside the gobo folders, left out", excerpt(k.res1, 60));
                else
                    b.losses.add("gobo image not found, left out", "gobo images not found, left out",
                                 excerpt(k.res1, 60));
                continue;
            }
            WheelSlot slot;
            slot.name = k.text.empty() ? std::filesystem::path(k.res1).stem().string() : k.text;
            slot.gobo = image->string();
            const int index =
                wheel_slot(wheel, slot, [](const WheelSlot& a, const WheelSlot& s) { return a.gobo == s.gobo; });
            if (shake) {
                const auto hz = span_in_words(k.text, {"hz"}, 0.0f, 100.0f);
                if (!hz) b.assumed(b.item(k));
                b.add(k, RangeKind::shake, hz.value_or(kAssumedShakeHz), index);
            } else {
                b.add(k, RangeKind::slot, {}, index);
            }
        } else if (k.preset == "GoboMacro" || k.preset == "GoboShakeMacro") {
            b.losses.add("gobo without an image, left out", "gobos without an image, left out", b.item(k));
        } else if (b.spin(k)) {
        } else if (k.preset.empty() && (has(t, "open") || t == "white" || has(t, "no gobo"))) {
            b.add(k, RangeKind::slot, {}, 0);
        } else {
            b.lost(k);
        }
    }
}

void map_prism(Builder& b, Wheel& wheel) {
    for (const Capability& k : b.channel.capabilities) {
        const std::string t = lower(k.text);
        const bool off = k.preset == "PrismEffectOff" ||
                         (k.preset.empty() && (has(t, "off") || has(t, "no prism") || has(t, "exclu") ||
                                               has(t, "open") || has(t, "out") || has(t, "no function")));
        const bool on = k.preset == "PrismEffectOn" ||
                        (k.preset.empty() && (has(t, "prism") || has(t, "facet") || has(t, "insert") || t == "on"));
        if (off) {
            b.add(k, RangeKind::slot, {}, 0);
        } else if (on) {
            WheelSlot slot;
            slot.name = k.text.empty() ? "Prism" : k.text;
            const auto facets = span_in_words(k.text, {"facet", "-facet"}, 2.0f, 64.0f);
            slot.facets = facets && facets->x == facets->y ? int(facets->x) : kAssumedPrismFacets;
            if (!facets)
                b.losses.add("prism without a facet count, 3 assumed", "prisms without a facet count, 3 assumed",
                             b.item(k));
            slot.linear_prism = has(t, "linear");
            b.add(k, RangeKind::slot, {}, wheel_slot(wheel, slot, [](const WheelSlot& a, const WheelSlot& s) {
                      return a.facets == s.facets && a.linear_prism == s.linear_prism;
                  }));
        } else {
            b.lost(k);
        }
    }
}

// An indexed angle or a rotation; the angles from the words ("0 to 540 deg") where they give them.
void map_rotation(Builder& b) {
    const auto indexed = [&](const Capability& k) {
        const auto deg = span_in_words(k.text, {"deg", "\xc2\xb0"}, -720.0f, 720.0f);
        if (!deg)
            b.losses.add("indexed rotation without angles, 0-360 degrees assumed",
                         "indexed rotations without angles, 0-360 degrees assumed", b.item(k));
        b.add(k, RangeKind::linear, deg.value_or(kAssumedIndexDeg));
    };
    if (b.channel.capabilities.empty()) {
        b.losses.add("indexed rotation without angles, 0-360 degrees assumed",
                     "indexed rotations without angles, 0-360 degrees assumed", b.channel.name);
        b.ranges.push_back({0, 255, RangeKind::linear, kAssumedIndexDeg.x, kAssumedIndexDeg.y, 0});
        return;
    }
    for (const Capability& k : b.channel.capabilities) {
        const std::string t = lower(k.text);
        if (k.preset == "RotationIndexed") {
            indexed(k);
        } else if (b.spin(k)) {
        } else if (k.preset.empty() && (has(t, "index") || has(t, "position") || has(t, "deg") || has(t, "\xc2\xb0"))) {
            indexed(k);
        } else {
            b.lost(k);
        }
    }
}

// The model's span of a continuous attribute, as the JSON reader's default_physical gives it.
glm::vec2 span_of(Function f, const FixtureType& type) {
    switch (f) {
        case Function::pan: return glm::vec2(-0.5f, 0.5f) * type.pan_range_deg;
        case Function::tilt: return glm::vec2(-0.5f, 0.5f) * type.tilt_range_deg;
        case Function::zoom: return {type.zoom_min_deg, type.zoom_max_deg};
        default: return {0.0f, 1.0f};
    }
}

std::optional<Attribute> continuous_attribute(Function f, const FixtureType& type) {
    switch (f) {
        case Function::pan: return Attribute::Pan;
        case Function::tilt: return Attribute::Tilt;
        case Function::dimmer: return Attribute::Dimmer;
        case Function::red: return Attribute::ColorAdd_R;
        case Function::green: return Attribute::ColorAdd_G;
        case Function::blue: return Attribute::ColorAdd_B;
        case Function::white: return Attribute::ColorAdd_W;
        // Cyan, magenta and yellow are CMY flags where the fixture has no emitters; beside red,
        // green and blue emitters they are emitters of their own, which the model lacks.
        case Function::cyan: return type.rgb ? std::nullopt : std::optional(Attribute::ColorSub_C);
        case Function::magenta: return type.rgb ? std::nullopt : std::optional(Attribute::ColorSub_M);
        case Function::yellow: return type.rgb ? std::nullopt : std::optional(Attribute::ColorSub_Y);
        case Function::cto: return Attribute::CTO;
        case Function::zoom: return Attribute::Zoom;
        case Function::focus: return Attribute::Focus1;
        case Function::iris: return Attribute::Iris;
        case Function::frost: return Attribute::Frost1;
        case Function::haze: return Attribute::Haze1;
        case Function::fan: return Attribute::Fan1;
        default: return std::nullopt;
    }
}

// A wheel with only its open hole, slot 0.
Wheel open_wheel(std::string name) {
    WheelSlot open;
    open.name = "Open";
    return Wheel{std::move(name), {open}};
}

// Where the shutter rests: the file's default if it lets light out, else the first open range,
// else a value in no range (which decodes to open), so that a look's dimmer lights the fixture.
std::uint32_t open_default(const std::vector<DmxRange>& ranges, std::uint32_t given) {
    const auto in = [&](std::uint32_t v) -> const DmxRange* {
        for (const DmxRange& r : ranges)
            if (v >= r.dmx_from && v <= r.dmx_to) return &r;
        return nullptr;
    };
    if (const DmxRange* r = in(given); !r || r->kind == RangeKind::open) return given;
    for (const DmxRange& r : ranges)
        if (r.kind == RangeKind::open) return r.dmx_from;
    for (std::uint32_t v = 0; v <= 255; ++v)
        if (!in(v)) return v;
    return given;
}

}  // namespace

std::vector<Mapped> map_channels(const std::vector<Channel>& channels, Wheels& wheels, Losses& losses) {
    FixtureType& type = wheels.type;
    std::vector<Role> roles;
    for (const Channel& c : channels) roles.push_back(role_of(c));
    const auto any = [&](std::initializer_list<Function> fs) {
        return std::any_of(roles.begin(), roles.end(), [&](const Role& r) {
            return !r.fine && std::find(fs.begin(), fs.end(), r.function) != fs.end();
        });
    };
    using enum Function;
    type.rgb = any({red, green, blue, white});
    type.cmy = !type.rgb && any({cyan, magenta, yellow});
    if (type.haze_percent > 0.0f) {
        find_haze_and_fan(channels, roles);
        // Some smoke machines carry LEDs; a hazer throws no light in the model.
        for (std::size_t i = 0; i < channels.size(); ++i)
            if (!roles[i].fine && (roles[i].function == dimmer || roles[i].function == shutter ||
                                   (roles[i].function >= red && roles[i].function <= yellow)))
                losses.add("light of a smoke machine not modelled (it throws none)",
                           "lights of a smoke machine not modelled (it throws none)", channels[i].name);
    }

    std::vector<Mapped> out(channels.size());
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const Channel& c = channels[i];
        const Role& role = roles[i];
        Mapped& m = out[i];
        m.default_value = std::uint32_t(c.default_value.value_or(0));
        const auto not_modelled = [&] {
            m.attribute.reset();
            m.lost = true;
        };
        if (role.function == none) continue;
        if (role.function == unmodelled) {
            not_modelled();
            continue;
        }
        if (role.fine) {
            // The low byte of a wheel selection adds nothing the model can show.
            if (const auto a = continuous_attribute(role.function, type)) {
                m.attribute = a;
                m.fine = true;
            } else {
                not_modelled();
            }
            continue;
        }
        Builder b{c, losses, {}};
        if (const auto a = continuous_attribute(role.function, type)) {
            map_continuous(b, span_of(role.function, type), role.reversed);
            m.attribute = a;
            // Moving heads rest pointing straight down unless the file says otherwise.
            if ((*a == Attribute::Pan || *a == Attribute::Tilt) && !c.default_value) m.default_value = 128;
        } else if (role.function == shutter) {
            map_shutter(b, role);
            m.attribute = Attribute::Shutter1;
        } else if (role.function == color_wheel && !wheels.color_wheel) {
            Wheel wheel = open_wheel("Color");
            map_color_wheel(b, wheel);
            if (!b.ranges.empty()) {
                type.color_wheel = std::move(wheel);
                wheels.color_wheel = &c;
                m.attribute = Attribute::Color1;
            }
        } else if (role.function == gobo_wheel && wheels.gobo_wheels.size() < 2) {
            Wheel wheel = open_wheel(c.name);
            map_gobo_wheel(b, wheel, wheels);
            if (!b.ranges.empty()) {
                type.gobo_wheels.push_back(std::move(wheel));
                wheels.gobo_wheels.push_back(&c);
                m.attribute = wheels.gobo_wheels.size() == 1 ? Attribute::Gobo1 : Attribute::Gobo2;
            }
        } else if (role.function == gobo_rotation && !wheels.gobo_wheels.empty()) {
            // It turns the wheel defined last before it (file order, as data sheets list them).
            map_rotation(b);
            m.attribute = wheels.gobo_wheels.size() == 1 ? Attribute::Gobo1PosRotate : Attribute::Gobo2PosRotate;
        } else if (role.function == prism && !wheels.prism) {
            Wheel wheel = open_wheel("Prism");
            map_prism(b, wheel);
            if (!b.ranges.empty()) {
                type.prism_wheel = std::move(wheel);
                wheels.prism = &c;
                m.attribute = Attribute::Prism1;
            }
        } else if (role.function == prism_rotation && wheels.prism) {
            map_rotation(b);
            m.attribute = Attribute::Prism1PosRotate;
        }
        if (!m.attribute || b.ranges.empty()) {
            not_modelled();
            continue;
        }
        std::sort(b.ranges.begin(), b.ranges.end(),
                  [](const DmxRange& x, const DmxRange& y) { return x.dmx_from < y.dmx_from; });
        if (*m.attribute == Attribute::Shutter1) {
            m.default_value = open_default(b.ranges, m.default_value);
            // Closed or strobing at every value (a strobe light, or "black out" where a data sheet
            // means "no strobe"): its closed rest is taken as open, so that a look's dimmer lights it.
            for (DmxRange& r : b.ranges)
                if (r.kind == RangeKind::closed && m.default_value >= r.dmx_from && m.default_value <= r.dmx_to) {
                    r.kind = RangeKind::open;
                    losses.add("shutter without an open setting (the closed rest taken as open)",
                               "shutters without an open setting (the closed rest taken as open)", c.name);
                }
        }
        m.ranges = std::move(b.ranges);
    }
    return out;
}

}  // namespace previs::io::qxf
