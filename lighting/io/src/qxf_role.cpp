// What a QLC+ channel is: by its channel preset, else by its group, its colour and words of its
// name (the older files carry no presets); a smoke machine's output and fan by their names.
#include <algorithm>
#include <array>
#include <utility>

#include "qxf_reader.hpp"

namespace previs::io::qxf {

namespace {

Role from_channel_preset(std::string preset) {
    Role role;
    if (preset.size() > 4 && preset.ends_with("Fine")) {
        role.fine = true;
        preset.resize(preset.size() - 4);
    }
    using enum Function;
    struct Entry {
        std::string_view preset;
        Function function;
        bool reversed = false;
    };
    static constexpr std::array kPresets{
        Entry{"PositionPan", pan},
        Entry{"PositionTilt", tilt},
        Entry{"IntensityDimmer", dimmer},
        Entry{"IntensityMasterDimmer", dimmer},
        Entry{"IntensityRed", red},
        Entry{"IntensityGreen", green},
        Entry{"IntensityBlue", blue},
        Entry{"IntensityWhite", white},
        Entry{"IntensityCyan", cyan},
        Entry{"IntensityMagenta", magenta},
        Entry{"IntensityYellow", yellow},
        Entry{"ColorCTOMixer", cto},
        Entry{"ColorMacro", color_wheel},
        Entry{"ColorWheel", color_wheel},
        Entry{"GoboWheel", gobo_wheel},
        Entry{"GoboIndex", gobo_rotation},
        Entry{"ShutterStrobeSlowFast", shutter},
        Entry{"ShutterStrobeFastSlow", shutter, true},
        Entry{"ShutterIris", iris},
        Entry{"ShutterIrisMinToMax", iris},
        Entry{"ShutterIrisMaxToMin", iris, true},
        Entry{"BeamFocus", focus},
        Entry{"BeamFocusNearFar", focus},
        Entry{"BeamFocusFarNear", focus, true},
        Entry{"BeamZoom", zoom},
        Entry{"BeamZoomSmallBig", zoom},
        Entry{"BeamZoomBigSmall", zoom, true},
        Entry{"PrismRotationSlowFast", prism_rotation},
        Entry{"PrismRotationFastSlow", prism_rotation},
        Entry{"NoFunction", none},
    };
    for (const Entry& e : kPresets)
        if (e.preset == preset) {
            role.function = e.function;
            role.reversed = e.reversed;
            role.strobe_only = starts_with(preset, "ShutterStrobe");
            return role;
        }
    role.function = unmodelled;
    return role;
}

Role from_group(const Channel& c) {
    using enum Function;
    Role role;
    role.fine = c.fine;
    const std::string name = lower(c.name);
    const auto& g = c.group;
    if (g == "Intensity") {
        static constexpr std::array<std::pair<std::string_view, Function>, 8> kColours{{{"Red", red},
                                                                                        {"Green", green},
                                                                                        {"Blue", blue},
                                                                                        {"White", white},
                                                                                        {"Cyan", cyan},
                                                                                        {"Magenta", magenta},
                                                                                        {"Yellow", yellow},
                                                                                        {"Generic", dimmer}}};
        role.function = c.colour.empty() ? dimmer : unmodelled;  // amber, UV, lime, indigo
        for (const auto& [colour, function] : kColours)
            if (c.colour == colour) role.function = function;
    } else if (g == "Pan") {
        role.function = pan;
    } else if (g == "Tilt") {
        role.function = tilt;
    } else if (g == "Colour") {
        role.function = has(name, "cyan")      ? cyan
                        : has(name, "magenta") ? magenta
                        : has(name, "yellow")  ? yellow
                        : has(name, "cto")     ? cto
                                               : color_wheel;
    } else if (g == "Gobo") {
        const bool images = std::any_of(c.capabilities.begin(), c.capabilities.end(),
                                        [](const Capability& k) { return !k.res1.empty(); });
        role.function = !images && (has(name, "rot") || has(name, "index")) ? gobo_rotation : gobo_wheel;
    } else if (g == "Prism") {
        const bool turns =
            !c.capabilities.empty() && std::all_of(c.capabilities.begin(), c.capabilities.end(),
                                                   [](const Capability& k) { return is_rotation_preset(k.preset); });
        role.function = has(name, "rot") || turns ? prism_rotation : prism;
    } else if (g == "Shutter") {
        role.function = has(name, "iris") ? iris : shutter;
    } else if (g == "Beam" || g == "Effect") {
        role.function = has(name, "frost")                  ? frost
                        : g == "Beam" && has(name, "zoom")  ? zoom
                        : g == "Beam" && has(name, "focus") ? focus
                        : g == "Beam" && has(name, "iris")  ? iris
                                                            : unmodelled;
    } else if (g == "Nothing") {
        role.function = none;
    }
    return role;
}


}  // namespace

Role role_of(const Channel& c) { return c.preset.empty() ? from_group(c) : from_channel_preset(c.preset); }

void find_haze_and_fan(const std::vector<Channel>& channels, std::vector<Role>& roles) {
    const auto output = [](const std::string& name) {
        const std::string n = lower(name);
        const bool timing = has(n, "duration") || has(n, "interval") || has(n, "time") || has(n, "delay");
        return !timing && (has(n, "haze") || has(n, "fog") || has(n, "smoke") || has(n, "pump") || has(n, "output") ||
                           has(n, "volume") || has(n, "density"));
    };
    std::optional<std::size_t> haze, fan;
    for (std::size_t i = 0; i < channels.size(); ++i) {
        if (roles[i].fine) continue;
        if (!fan && has(lower(channels[i].name), "fan")) fan = i;
        else if (!haze && output(channels[i].name)) haze = i;
    }
    if (!haze)
        for (std::size_t i = 0; i < channels.size() && !haze; ++i)
            if (!roles[i].fine && roles[i].function == Function::dimmer) haze = i;
    if (haze) roles[*haze] = Role{Function::haze};
    if (fan) roles[*fan] = Role{Function::fan};
}

std::string_view motion_of(const Channel& channel) {
    const Role role = role_of(channel);
    if (role.fine) return {};
    switch (role.function) {
        case Function::pan: return "Pan";
        case Function::tilt: return "Tilt";
        case Function::zoom: return "Zoom";
        default: return {};
    }
}

}  // namespace previs::io::qxf
