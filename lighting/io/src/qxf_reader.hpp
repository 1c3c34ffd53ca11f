// What the .qxf reader's parts share: a QLC+ channel and its capabilities as read (and bounded)
// from the file (qxf_file.cpp), what the channel is (qxf_role.cpp), the losses an import collects
// (one line per kind), and the mapping of a channel onto an attribute with its DMX ranges
// (qxf_channel.cpp), which qxf_file.cpp places into each mode.
#pragma once

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/fixture_type.hpp"

namespace previs::io::qxf {

struct Capability {
    int min = 0;  // inclusive, 8-bit
    int max = 0;
    std::string preset;  // QLC+'s capability preset ("ShutterOpen"), empty where none
    std::string res1;    // a gobo image path, a colour "#rrggbb" or a number, by preset
    std::string res2;    // a second colour or number
    std::string text;    // what the capability does, in words
};

struct Channel {
    std::string name;
    std::string preset;                    // QLC+'s channel preset ("PositionPan"); empty for a channel of a group
    std::string group;                     // <Group>: Intensity, Colour, Gobo, Prism, Shutter, Beam, Pan, Tilt, ...
    bool fine = false;                     // <Group Byte="1">: the low byte of a 16-bit pair
    std::string colour;                    // <Colour> of an Intensity channel: Red, Green, Blue, White, ...
    std::optional<int> default_value;      // 8-bit
    std::vector<Capability> capabilities;  // sorted by min, not overlapping
};

// What a channel is, before its capabilities are read (qxf_role.cpp).
enum class Function {  // none: QLC+'s "no function"; unmodelled: a loss
    none,
    unmodelled,
    pan,
    tilt,
    dimmer,
    red,
    green,
    blue,
    white,
    cyan,
    magenta,
    yellow,
    cto,
    zoom,
    focus,
    iris,
    frost,
    shutter,
    haze,
    fan,
    color_wheel,
    gobo_wheel,
    gobo_rotation,
    prism,
    prism_rotation,
};

struct Role {
    Function function = Function::unmodelled;
    bool fine = false;
    bool reversed = false;     // DMX 0 is the far end (big zoom, far focus, open iris)
    bool strobe_only = false;  // a strobe channel without capabilities
};

// By its channel preset (QLC+ 4.12 and later), else by its group, its colour and words of its name.
Role role_of(const Channel& channel);

// A smoke machine's or hazer's output and fan, which QLC+ has no presets for: the first channel
// named for its output, else its dimmer, becomes `haze`; the first named for its fan `fan`.
void find_haze_and_fan(const std::vector<Channel>& channels, std::vector<Role>& roles);

// The words of names and capabilities, compared in lower case.
inline std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}
inline bool has(std::string_view text, std::string_view word) { return text.find(word) != std::string_view::npos; }
inline bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }
inline bool is_rotation_preset(std::string_view preset) { return starts_with(preset, "Rotation"); }

// Losses of an import, by kind, each kind one line of FixtureType::import_losses:
// "3 channels not modelled: Macro, Reset, Effect speed".
class Losses {
public:
    // `one` and `many` name the kind in the singular and the plural ("channel not modelled").
    void add(const std::string& one, const std::string& many, const std::string& item);
    std::vector<std::string> lines() const;

private:
    struct Kind {
        std::string one, many;
        std::vector<std::string> items;
    };
    std::vector<Kind> kinds_;
};

// What one channel becomes in every mode that uses it: an attribute with 8-bit ranges and a
// default, or nothing: a loss, or (QLC+'s "no function") not.
struct Mapped {
    std::optional<Attribute> attribute;
    bool fine = false;  // the low byte of `attribute`'s pair
    std::vector<DmxRange> ranges;
    std::uint32_t default_value = 0;
    bool lost = false;  // not modelled, and so a loss
};

// The wheels a fixture's channels fill as they are mapped, and where its gobo images are.
struct Wheels {
    FixtureType& type;
    std::vector<std::filesystem::path> gobo_folders;  // tried in order
    const Channel* color_wheel = nullptr;             // the channel that defines the wheel
    std::vector<const Channel*> gobo_wheels;          // at most two
    const Channel* prism = nullptr;
};

// "Pan", "Tilt" or "Zoom" for a channel that drives one (its high byte), else empty: the physical
// data's travel and lens matter to those channels.
std::string_view motion_of(const Channel& channel);

// Maps every channel of the fixture (in file order, so that a gobo rotation channel follows the
// wheel before it); fills type.color_wheel, gobo_wheels and prism_wheel and the cmy and rgb
// flags. Channel i of `channels` becomes element i of the result.
std::vector<Mapped> map_channels(const std::vector<Channel>& channels, Wheels& wheels, Losses& losses);

}  // namespace previs::io::qxf
