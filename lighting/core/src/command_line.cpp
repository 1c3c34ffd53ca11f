#include "previs/core/command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <span>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/effect.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

constexpr CommandVerb kVerbs[] = {
    {"select", "SELECTION", "select exactly these: 101 thru 108, 101 + 103 - 105, 301.2, group 2, 101-104, 201", true},
    {"at", "LEVEL | full | out | FEATURE N", "dimmer in percent (at 50), or preset N of a feature (at position 3)",
     true},
    {"pan", "DEGREES", "pan (several values on one line: pan 30 tilt -20)", true},
    {"tilt", "DEGREES", "tilt", true},
    {"colour", "NAME | SLOT | R,G,B", "a colour wheel slot by name or number, or a filter (colour 1,0.5,0)", true},
    {"gobo", "NAME | SLOT [shake HZ] | rotate DEGREES | spin RPM",
     "a slot of the first gobo wheel (gobo 3, gobo Star, gobo 3 shake 2), its indexed rotation or its spin", true},
    {"gobo2", "NAME | SLOT [shake HZ] | rotate DEGREES | spin RPM", "the same on the second gobo wheel", true},
    {"zoom", "DEGREES", "the beam angle", true},
    {"focus", "0..1", "focus", true},
    {"iris", "0..1", "iris (1 = open)", true},
    {"frost", "0..1", "frost", true},
    {"prism", "NAME | SLOT | rotate DEGREES | spin RPM", "a prism wheel slot (0 = none), its rotation or its spin",
     true},
    {"shutter", "open | closed", "open or close the shutter", true},
    {"strobe", "HZ", "strobe the shutter", true},
    {"haze", "LEVEL [fan LEVEL]", "a hazer's output and fan in percent (haze 60 fan 50)", true},
    {"fan", "WHAT FROM TO [centre | mirror]",
     "spread pan, tilt, zoom, dimmer, focus, iris or frost over the selection in its order", true},
    {"aim", "at X,Y,Z | line X,Y,Z X,Y,Z | area X,Y,Z X,Y,Z | under",
     "aim the selection at a point, each at its own point along a line or over an area, or straight down", true},
    {"effect", "WORDS | stop [N]",
     "run an effect on the selection (effect circle size 20 rate 0.5 spread 360), or stop the programmer's", true},
    {"store", "group N | FEATURE N", "store the selection as group N, or its values as preset N", true},
    {"record", "[[cue] N] [TIMES] [label TEXT]",
     "record the programmer into a new cue (the next number if none) with its times: fade S, delay S, follow S "
     "(or off), a group's (position, colour, beam, intensity) fade S and delay S, stop effect N,N"},
    {"cue", "N TIMES [label TEXT]", "change a cue's times or label (cue 5 fade 3 colour delay 1 label ballyhoo)"},
    {"update", "", "merge the programmer into the current cue"},
    {"go", "", "the next cue"},
    {"back", "", "the previous cue"},
    {"goto", "[cue] N", "go to cue N"},
    {"release", "", "release playback"},
    {"clear", "", "empty the programmer"},
    {"patch", "TYPE|FILE [COUNT] [at UNIVERSE.ADDRESS] [number N]",
     "add COUNT fixtures of TYPE (led_par) or of a .gdtf or .qxf file"},
    {"hang", "X,Y,Z X,Y,Z", "spread the selection on a truss between two points (m)", true},
    {"save", "[camera NAME]", "save the show and its cue list, or keep the view's camera with the show as NAME"},
    {"undo", "", "undo the last edit"},
    {"redo", "", "redo the edit undone"},
    {"import", "FILE.mvr", "add an MVR's fixtures and venue objects"},
    {"export", "FILE.mvr", "write the show as an MVR"},
};

constexpr std::string_view kFeatureWords[] = {"intensity", "position", "colour", "beam", "focus"};
constexpr int kMaxPoolNumber = 9999;  // groups and presets

const CommandVerb* find_verb(std::string_view name) {
    for (const CommandVerb& v : kVerbs)
        if (v.name == name) return &v;
    return nullptr;
}

// "(patch, select, ...)": what a refusal offers.
std::string verb_list() {
    std::string list = "(";
    for (const CommandVerb& v : kVerbs) list += (list.size() > 1 ? ", " : "") + std::string(v.name);
    return list + ")";
}

// The line's words, split at spaces and tabs; a word in double quotes may hold them ("patch
// \"My Types/Spot.gdtf\" 4"), the quotes left out. Refused where a quote is not closed.
Result<std::vector<std::string_view>> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i < line.size() && line[i] == '"') {
            const std::size_t close = line.find('"', i + 1);
            if (close == std::string_view::npos)
                return fail("command line: the quote at byte " + std::to_string(i + 1) + " is not closed");
            out.push_back(line.substr(i + 1, close - i - 1));
            i = close + 1;
            continue;
        }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// "X,Y,Z" in metres, each finite and within the show file's coordinates.
std::optional<glm::vec3> point(std::string_view word) {
    glm::vec3 p{0.0f};
    const char* at = word.data();
    const char* const end = word.data() + word.size();
    for (int axis = 0; axis < 3; ++axis) {
        if (axis > 0) {
            if (at == end || *at != ',') return std::nullopt;
            ++at;
        }
        const auto [next, ec] = std::from_chars(at, end, p[axis]);
        if (ec != std::errc() || !std::isfinite(p[axis]) || std::abs(p[axis]) > kMaxCoordinate) return std::nullopt;
        at = next;
    }
    if (at != end) return std::nullopt;
    return p;
}

Result<Command> parse_patch(std::span<const std::string_view> args) {
    if (args.empty()) return fail("patch: expected a fixture type");
    if (auto name = check_name("patch: type", args[0]); !name) return std::unexpected(name.error());
    PatchCommand patch;
    patch.type = std::string(args[0]);
    std::size_t i = 1;
    if (i < args.size() && args[i] != "at" && args[i] != "number") {
        const auto count = whole_number(args[i], 1, kMaxAddCount);
        if (!count)
            return fail("patch: expected a fixture count 1.." + std::to_string(kMaxAddCount) + ", got " +
                        in_quotes(args[i]));
        patch.count = *count;
        ++i;
    }
    while (i < args.size()) {
        const std::string_view key = args[i];
        if (key != "at" && key != "number") return fail("patch: unexpected " + in_quotes(key));
        if (i + 1 == args.size()) return fail("patch: expected a value after " + in_quotes(key));
        const bool given = key == "at" ? patch.universe.has_value() : patch.number.has_value();
        if (given) return fail("patch: " + in_quotes(key) + " given twice");
        const std::string_view value = args[i + 1];
        if (key == "at") {
            const std::size_t dot = value.find('.');
            const auto universe =
                dot == std::string_view::npos ? std::nullopt : whole_number(value.substr(0, dot), 1, kMaxUniverse);
            const auto address = dot == std::string_view::npos
                                     ? std::nullopt
                                     : whole_number(value.substr(dot + 1), 1, kSlotsPerUniverse);
            if (!universe || !address)
                return fail("patch: expected UNIVERSE.ADDRESS (1.." + std::to_string(kMaxUniverse) + " . 1.." +
                            std::to_string(kSlotsPerUniverse) + ") after \"at\", got " + in_quotes(value));
            patch.universe = universe;
            patch.address = address;
        } else {
            const auto number = whole_number(value, 1, kMaxFixtureNumber);
            if (!number)
                return fail("patch: expected a fixture number 1.." + std::to_string(kMaxFixtureNumber) +
                            " after \"number\", got " + in_quotes(value));
            patch.number = number;
        }
        i += 2;
    }
    return patch;
}

Result<Command> parse_hang(std::span<const std::string_view> args) {
    if (args.size() != 2) return fail("hang: expected two points X,Y,Z X,Y,Z (metres), the truss's ends");
    HangCommand hang;
    for (std::size_t k = 0; k < 2; ++k) {
        const auto p = point(args[k]);
        if (!p)
            return fail("hang: expected a point X,Y,Z within " + std::to_string(int(kMaxCoordinate)) + " m, got " +
                        in_quotes(args[k]));
        (k == 0 ? hang.from : hang.to) = *p;
    }
    return hang;
}

// What follows args[i - 1], for a refusal: the word, or the line's end.
std::string got(std::span<const std::string_view> args, std::size_t i) {
    return i < args.size() ? in_quotes(args[i]) : std::string("the end of the line");
}

// A whole word as a finite number within +-limit.
std::optional<float> number(std::string_view word, float lo, float hi) {
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value) || value < lo || value > hi)
        return std::nullopt;
    return value;
}

bool is_feature(std::string_view word) { return std::ranges::find(kFeatureWords, word) != std::end(kFeatureWords); }

// "a, b, c": words as a refusal lists them.
std::string comma_list(std::span<const std::string_view> words) {
    std::string list;
    for (const std::string_view w : words) list += (list.empty() ? "" : ", ") + std::string(w);
    return list;
}

std::string feature_list() { return comma_list(kFeatureWords); }

// "FEATURE N" or "group N" after `verb`; the pool number, or why not.
Result<int> pool_number(std::string_view verb, std::string_view what, std::span<const std::string_view> args,
                        std::size_t i) {
    const auto n = i < args.size() ? whole_number(args[i], 1, kMaxPoolNumber) : std::nullopt;
    if (!n)
        return fail(std::string(verb) + ": expected a " + std::string(what) + " number 1.." +
                    std::to_string(kMaxPoolNumber) + ", got " + got(args, i));
    if (i + 1 < args.size()) return fail(std::string(verb) + ": unexpected " + in_quotes(args[i + 1]));
    return *n;
}

// A wheel slot's word: its number (0 = open) or its name.
void slot_value(std::string_view word, ValueSet& value) {
    if (const auto slot = whole_number(word, 0, 255)) value.slot = slot;
    else value.slot_name = std::string(word);
}

// "R,G,B", each 0..1.
std::optional<glm::vec3> filter(std::string_view word) {
    glm::vec3 rgb{0.0f};
    std::size_t at = 0;
    for (int c = 0; c < 3; ++c) {
        const std::size_t comma = c < 2 ? word.find(',', at) : word.size();
        if (comma == std::string_view::npos) return std::nullopt;
        const auto v = number(word.substr(at, comma - at), 0.0f, 1.0f);
        if (!v) return std::nullopt;
        rgb[c] = *v;
        at = comma + 1;
    }
    return rgb;
}

// The words a value may begin with ("color" is colour too), in the order a refusal lists them.
constexpr std::string_view kValueWords[] = {"at",   "pan",   "tilt", "colour", "gobo",    "gobo2",  "prism",
                                            "zoom", "focus", "iris", "frost",  "shutter", "strobe", "haze"};

bool is_value_word(std::string_view word) {
    return word == "color" || std::ranges::find(kValueWords, word) != std::end(kValueWords);
}

// "gobo 3 [shake HZ]", "gobo rotate DEG", "gobo spin RPM" (and gobo2's, prism's without shake) from
// words[i]: the values and how many words they took, or why not.
Result<std::size_t> parse_wheel_value(std::span<const std::string_view> words, std::size_t i,
                                      std::vector<ValueSet>& out) {
    const std::string_view key = words[i];
    const Param slot_param = key == "gobo" ? Param::Gobo1 : key == "gobo2" ? Param::Gobo2 : Param::Prism1;
    const Param turn_param = key == "gobo" ? Param::Gobo1Pos : key == "gobo2" ? Param::Gobo2Pos : Param::Prism1Pos;
    const bool shakes = key != "prism";
    const auto expected = [&](std::size_t at, std::string_view what) {
        return fail(std::string(key) + ": expected " + std::string(what) + ", got " + got(words, at));
    };
    if (i + 1 >= words.size()) return expected(i + 1, "a slot name or number, rotate DEGREES or spin RPM");
    const std::string_view word = words[i + 1];
    if (word == "rotate" || word == "spin") {
        const bool spin = word == "spin";
        const float limit = spin ? kMaxSpinRpm : kMaxRotationDeg;
        const auto v = i + 2 < words.size() ? number(words[i + 2], -limit, limit) : std::nullopt;
        if (!v)
            return fail(std::string(key) + " " + std::string(word) + ": expected " +
                        (spin ? "rpm -1000..1000" : "degrees -720..720") + ", got " + got(words, i + 2));
        out.push_back(spin ? ValueSet{.param = turn_param, .rate = *v} : ValueSet{.param = turn_param, .number = *v});
        return 3;
    }
    ValueSet value{.param = slot_param};
    slot_value(word, value);
    if (shakes && i + 2 < words.size() && words[i + 2] == "shake") {
        const auto hz = i + 3 < words.size() ? number(words[i + 3], 0.0f, kMaxRateHz) : std::nullopt;
        if (!hz) return fail(std::string(key) + " shake: expected Hz 0..100, got " + got(words, i + 3));
        value.rate = *hz;
        out.push_back(std::move(value));
        return 4;
    }
    out.push_back(std::move(value));
    return 2;
}

// One value's words from words[i] ("at 50", "gobo 3 shake 2", "haze 60 fan 50"): the values and
// how many words they took, or why not.
Result<std::size_t> parse_value(std::span<const std::string_view> words, std::size_t i, std::vector<ValueSet>& out) {
    const std::string_view key = words[i];
    const std::string name = key == "color" ? "colour" : std::string(key);
    const auto expected = [&](std::string_view what) {
        return fail(name + ": expected " + std::string(what) + ", got " + got(words, i + 1));
    };
    const std::string_view word = i + 1 < words.size() ? words[i + 1] : std::string_view();
    const bool has = i + 1 < words.size();
    ValueSet value;
    if (key == "at" || key == "haze") {
        value.param = key == "at" ? Param::Dimmer : Param::Haze1;
        const auto level = has ? number(word, 0.0f, 100.0f) : std::nullopt;
        if (word == "full") value.number = 1.0f;
        else if (word == "out") value.number = 0.0f;
        else if (level) value.number = *level / 100.0f;
        else if (key == "at") return expected("a level 0..100, full or out, or a preset (" + feature_list() + ") N");
        else return expected("an output 0..100 %, full or out");
        out.push_back(value);
        if (key == "haze" && i + 2 < words.size() && words[i + 2] == "fan") {
            const auto fan = i + 3 < words.size() ? number(words[i + 3], 0.0f, 100.0f) : std::nullopt;
            if (!fan) return fail("haze fan: expected a speed 0..100 %, got " + got(words, i + 3));
            out.push_back({.param = Param::Fan1, .number = *fan / 100.0f});
            return 4;
        }
        return 2;
    }
    if (key == "gobo" || key == "gobo2" || key == "prism") return parse_wheel_value(words, i, out);
    if (key == "pan" || key == "tilt") {
        value.param = key == "pan" ? Param::Pan : Param::Tilt;
        const auto deg = has ? number(word, -kMaxCoordinate, kMaxCoordinate) : std::nullopt;
        if (!deg) return expected("degrees");
        value.number = *deg;
    } else if (key == "zoom") {
        value.param = Param::Zoom;
        const auto deg = has ? number(word, 0.0f, 180.0f) : std::nullopt;
        if (!deg || *deg <= 0.0f) return expected("a beam angle in degrees (0..180]");
        value.number = *deg;
    } else if (key == "focus" || key == "iris" || key == "frost") {
        value.param = key == "focus" ? Param::Focus1 : key == "iris" ? Param::Iris : Param::Frost1;
        const auto level = has ? number(word, 0.0f, 1.0f) : std::nullopt;
        if (!level) return expected("0..1");
        value.number = *level;
    } else if (key == "colour" || key == "color") {
        value.param = Param::Color;
        if (!has) return expected("a slot name or number, or a filter R,G,B (0..1)");
        if (word.find(',') != std::string_view::npos) {
            value.rgb = filter(word);
            if (!value.rgb) return expected("a slot name or number, or a filter R,G,B (0..1)");
        } else {
            slot_value(word, value);
        }
    } else if (key == "shutter") {
        value.param = Param::Shutter1;
        if (word != "open" && word != "closed") return expected("open or closed (strobe HZ for a strobe)");
        value.mode = word == "open" ? ShutterMode::open : ShutterMode::closed;
    } else if (key == "strobe") {
        value.param = Param::Shutter1;
        const auto hz = has ? number(word, 0.0f, kMaxRateHz) : std::nullopt;
        if (!hz || *hz <= 0.0f) return expected("a rate in Hz (0..100]");
        value.mode = ShutterMode::strobe;
        value.rate = *hz;
    } else {
        return fail("unexpected " + in_quotes(key) + " (values: " + comma_list(kValueWords) + ")");
    }
    out.push_back(std::move(value));
    return 2;
}

// "at 50 pan 30 tilt -20 colour red ..." (or "at position 3", a preset, alone).
Result<Command> parse_values(std::span<const std::string_view> words) {
    if (words.size() >= 2 && words[0] == "at" && is_feature(words[1])) {
        const auto n = pool_number("at", "preset", words, 2);
        if (!n) return std::unexpected(n.error());
        return PresetCommand{std::string(words[1]), *n};
    }
    ValuesCommand values;
    std::size_t i = 0;
    while (i < words.size()) {
        std::vector<ValueSet> parsed;
        const auto took = parse_value(words, i, parsed);
        if (!took) return std::unexpected(took.error());
        for (ValueSet& value : parsed) {
            if (std::ranges::any_of(values.values, [&](const ValueSet& v) { return v.param == value.param; }))
                return fail(in_quotes(words[i] == "color" ? "colour" : words[i]) + " given twice");
            values.values.push_back(std::move(value));
        }
        i += *took;
    }
    return values;
}

Result<Command> parse_fan(std::span<const std::string_view> args) {
    struct Fannable {
        std::string_view name;
        Param param;
        float lo, hi, scale;  // the typed values' bounds, and what turns them into the parameter's
    };
    static constexpr Fannable kFannable[] = {
        {"pan", Param::Pan, -kMaxCoordinate, kMaxCoordinate, 1.0f},
        {"tilt", Param::Tilt, -kMaxCoordinate, kMaxCoordinate, 1.0f},
        {"zoom", Param::Zoom, 0.0f, 180.0f, 1.0f},
        {"dimmer", Param::Dimmer, 0.0f, 100.0f, 0.01f},
        {"focus", Param::Focus1, 0.0f, 1.0f, 1.0f},
        {"iris", Param::Iris, 0.0f, 1.0f, 1.0f},
        {"frost", Param::Frost1, 0.0f, 1.0f, 1.0f},
    };
    const Fannable* what = nullptr;
    for (const Fannable& f : kFannable)
        if (!args.empty() && args[0] == f.name) what = &f;
    if (!what)
        return fail("fan: expected what to fan (pan, tilt, zoom, dimmer, focus, iris, frost), got " + got(args, 0));
    FanCommand fan{.param = what->param};
    for (std::size_t k = 1; k <= 2; ++k) {
        const auto v = k < args.size() ? number(args[k], what->lo, what->hi) : std::nullopt;
        if (!v)
            return fail("fan: expected two values FROM TO (" + std::string(what->name) + " " +
                        (what->scale == 1.0f && what->hi == 1.0f ? "0..1"
                         : what->hi == 100.0f                    ? "0..100 %"
                                                                 : "degrees") +
                        "), got " + got(args, k));
        (k == 1 ? fan.from : fan.to) = *v * what->scale;
    }
    if (args.size() > 3) {
        if (args[3] == "centre" || args[3] == "center") fan.shape = FanShape::centre;
        else if (args[3] == "mirror") fan.shape = FanShape::mirror;
        else return fail("fan: expected a shape (centre, mirror), got " + in_quotes(args[3]));
    }
    if (args.size() > 4) return fail("fan: unexpected " + in_quotes(args[4]));
    return fan;
}

Result<Command> parse_aim(std::span<const std::string_view> args) {
    AimCommand aim;
    std::size_t points = 0;
    if (!args.empty() && args[0] == "at") aim.shape = AimShape::point, points = 1;
    else if (!args.empty() && args[0] == "line") aim.shape = AimShape::line, points = 2;
    else if (!args.empty() && args[0] == "area") aim.shape = AimShape::area, points = 2;
    else if (!args.empty() && args[0] == "under") aim.shape = AimShape::under;
    else return fail("aim: expected at X,Y,Z, line X,Y,Z X,Y,Z, area X,Y,Z X,Y,Z or under, got " + got(args, 0));
    for (std::size_t k = 1; k <= points; ++k) {
        const auto p = k < args.size() ? point(args[k]) : std::nullopt;
        if (!p)
            return fail("aim " + std::string(args[0]) + ": expected a point X,Y,Z within " +
                        std::to_string(int(kMaxCoordinate)) + " m, got " + got(args, k));
        (k == 1 ? aim.a : aim.b) = *p;
    }
    if (args.size() > points + 1)
        return fail("aim " + std::string(args[0]) + ": unexpected " + in_quotes(args[points + 1]));
    return aim;
}

Result<Command> parse_store(std::span<const std::string_view> args) {
    if (!args.empty() && args[0] == "group") {
        const auto n = pool_number("store", "group", args, 1);
        if (!n) return std::unexpected(n.error());
        return StoreGroupCommand{*n};
    }
    if (args.empty() || !is_feature(args[0]))
        return fail("store: expected group N or a preset (" + feature_list() + ") N, got " + got(args, 0));
    const auto n = pool_number("store", "preset", args, 1);
    if (!n) return std::unexpected(n.error());
    return StorePresetCommand{std::string(args[0]), *n};
}

// The rest of the line from `args`'s first word: a file name or a label may have spaces (or be
// one word in quotes).
std::string rest_of(std::string_view line, std::span<const std::string_view> args) {
    const std::size_t from = std::size_t(args.front().data() - line.data());
    if (args.size() == 1 && from > 0 && line[from - 1] == '"') return std::string(args.front());
    return std::string(line.substr(from, line.find_last_not_of(" \t") + 1 - from));
}

// A cue's seconds: 0..kMaxCueSeconds, read as a double as cue files read them.
std::optional<double> seconds(std::string_view word) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !(value >= 0.0 && value <= kMaxCueSeconds))
        return std::nullopt;
    return value;
}

// The group a cue's times name: position, colour (color), beam, intensity.
std::optional<std::size_t> time_group(std::string_view word) {
    if (word == "color") return std::size_t(ParamGroup::color);
    const auto at = std::ranges::find(kTimeGroupWords, word);
    return at == kTimeGroupWords.end() ? std::nullopt : std::optional(std::size_t(at - kTimeGroupWords.begin()));
}

// "1,2": effect numbers, each once.
std::optional<std::vector<int>> effect_numbers(std::string_view word) {
    std::vector<int> numbers;
    std::size_t at = 0;
    while (at <= word.size()) {
        const std::size_t comma = std::min(word.find(',', at), word.size());
        const auto n = whole_number(word.substr(at, comma - at), 1, kMaxEffectNumber);
        if (!n || std::ranges::find(numbers, *n) != numbers.end()) return std::nullopt;
        numbers.push_back(*n);
        at = comma + 1;
    }
    return numbers;
}

// A cue's times and label (CueEdit) from args[i] to the line's end.
Result<CueEdit> cue_edit(std::string_view verb, std::string_view line, std::span<const std::string_view> args,
                         std::size_t i) {
    CueEdit edit;
    std::optional<std::size_t> group;  // the group whose times the words give; none: the cue's
    std::string_view group_word;
    const std::string who = std::string(verb) + ": ";
    while (i < args.size()) {
        const std::string_view key = args[i];
        if (key == "label") {
            if (i + 1 == args.size()) return fail(who + "expected a label after \"label\"");
            const std::string label = rest_of(line, args.subspan(i + 1));
            if (auto ok = check_name(who + "label", label); !ok) return std::unexpected(ok.error());
            edit.label = label;
            return edit;
        }
        if (const auto g = time_group(key)) {
            if (i + 1 == args.size() || (args[i + 1] != "fade" && args[i + 1] != "delay"))
                return fail(who + "expected fade or delay after " + in_quotes(key) + ", got " + got(args, i + 1));
            group = g;
            group_word = key;
            ++i;
            continue;
        }
        if (key == "stop") {
            if (edit.stop_effects) return fail(who + "\"stop\" given twice");
            if (i + 1 == args.size() || args[i + 1] != "effect")
                return fail(who + "expected \"effect\" after \"stop\", got " + got(args, i + 1));
            const auto numbers = i + 2 < args.size() ? effect_numbers(args[i + 2]) : std::nullopt;
            if (!numbers)
                return fail(who + "expected effect numbers 1..9999 (stop effect 1,2), got " + got(args, i + 2));
            edit.stop_effects = *numbers;
            i += 3;
            continue;
        }
        if (key != "fade" && key != "delay" && key != "follow")
            return fail(who + "unexpected " + in_quotes(key) +
                        " (fade, delay, follow, position, colour, beam, intensity, stop, label)");
        if (key == "follow") {
            if (edit.follow_s) return fail(who + "\"follow\" given twice");
            const bool off = i + 1 < args.size() && args[i + 1] == "off";
            const auto s = off || i + 1 == args.size() ? std::nullopt : seconds(args[i + 1]);
            if (!off && !s)
                return fail(who + "expected seconds 0..86400 or off after \"follow\", got " + got(args, i + 1));
            edit.follow_s.emplace(s);
            i += 2;
            continue;
        }
        const std::string what = (group ? std::string(group_word) + " " : "") + std::string(key);
        std::optional<double>& field = !group          ? (key == "fade" ? edit.fade_s : edit.delay_s)
                                       : key == "fade" ? edit.group_fade_s[*group]
                                                       : edit.group_delay_s[*group];
        if (field) return fail(who + in_quotes(what) + " given twice");
        field = i + 1 < args.size() ? seconds(args[i + 1]) : std::nullopt;
        if (!field)
            return fail(who + "expected seconds 0..86400 after " + in_quotes(what) + ", got " + got(args, i + 1));
        i += 2;
    }
    return edit;
}

// "[cue] N" after `verb` (record: optional), then the cue's times and label.
Result<std::pair<std::optional<CueNumber>, CueEdit>> cue_words(std::string_view verb, std::string_view line,
                                                               std::span<const std::string_view> args, bool optional) {
    std::size_t i = !args.empty() && args[0] == "cue" ? 1 : 0;
    std::optional<CueNumber> cue = i < args.size() ? CueNumber::parse(args[i]) : std::nullopt;
    if (cue) ++i;
    else if (!optional || i == 1)
        return fail(std::string(verb) + ": expected a cue number (1, 1.5, 12.25), got " + got(args, i));
    auto edit = cue_edit(verb, line, args, i);
    if (!edit) return std::unexpected(edit.error());
    return std::pair{cue, std::move(*edit)};
}

Result<Command> parse_verb(std::string_view line, std::span<const std::string_view> all) {
    const std::string_view name = all[0];
    const std::span<const std::string_view> args = all.subspan(1);
    if (name == "patch") return parse_patch(args);
    if (name == "hang") return parse_hang(args);
    if (name == "fan") return parse_fan(args);
    if (name == "aim") return parse_aim(args);
    if (name == "store") return parse_store(args);
    if (is_value_word(name)) return parse_values(all);
    if (name == "effect") {
        if (args.empty()) return fail("effect: expected the effect's words, as in \"effect circle size 20 rate 0.5\"");
        return EffectCommand{std::vector<std::string>(args.begin(), args.end())};
    }
    if (name == "record" || name == "cue") {
        auto cue = cue_words(name, line, args, name == "record");
        if (!cue) return std::unexpected(cue.error());
        if (name == "record") return RecordCommand{cue->first, std::move(cue->second)};
        if (cue->second.empty())
            return fail("cue: expected fade, delay, follow, position, colour, beam, intensity, stop or label after " +
                        in_quotes(cue->first->text()) + ", got the end of the line");
        return CueCommand{*cue->first, std::move(cue->second)};
    }
    if (name == "goto") {
        const std::size_t i = !args.empty() && args[0] == "cue" ? 1 : 0;
        const auto cue = i < args.size() ? CueNumber::parse(args[i]) : std::nullopt;
        if (!cue) return fail("goto: expected a cue number (1, 1.5, 12.25), got " + got(args, i));
        if (i + 1 < args.size()) return fail("goto: unexpected " + in_quotes(args[i + 1]));
        return GotoCommand{*cue};
    }
    if (name == "import" || name == "export") {
        if (args.empty()) return fail(std::string(name) + ": expected an MVR file");
        if (name == "import") return ImportCommand{rest_of(line, args)};
        return ExportCommand{rest_of(line, args)};
    }
    if (name == "save" && !args.empty() && args[0] == "camera") {
        if (args.size() == 1) return fail("save camera: expected a camera name, as in \"save camera balcony\"");
        const std::string camera = rest_of(line, args.subspan(1));
        if (auto bounded = check_name("save camera: name", camera); !bounded) return std::unexpected(bounded.error());
        return SaveCommand{camera};
    }
    if (find_verb(name) && !find_verb(name)->takes_selection) {
        if (!args.empty()) return fail(std::string(name) + ": unexpected " + in_quotes(args[0]));
        if (name == "save") return SaveCommand{};
        if (name == "undo") return UndoCommand{};
        if (name == "redo") return RedoCommand{};
        if (name == "update") return UpdateCommand{};
        if (name == "go") return GoCommand{};
        if (name == "back") return BackCommand{};
        if (name == "release") return ReleaseCommand{};
        return ClearCommand{};
    }
    return fail("unknown command " + in_quotes(name) + " " + verb_list());
}

}  // namespace

Result<CommandLine> parse_command(std::string_view line) {
    if (auto bounded = check_length(line, kMaxCommandBytes); !bounded)
        return fail("command line: " + bounded.error().message);
    const auto split = words(line);
    if (!split) return std::unexpected(split.error());
    const std::vector<std::string_view>& all = *split;
    if (all.empty()) return fail("expected a command or a selection " + verb_list());
    // "select SELECTION" says it in a word; a line may also begin with one.
    const bool select = all[0] == "select";
    const std::span<const std::string_view> rest = std::span(all).subspan(select ? 1 : 0);
    auto selection = parse_selection(rest);
    if (!selection) return fail("select: " + selection.error().message);
    CommandLine parsed{.selection = std::move(selection->selection)};
    const std::span<const std::string_view> verb = rest.subspan(selection->words);
    if (select && !parsed.selection)
        return fail("select: expected a selection such as \"101 thru 108\" or \"101-104, 201\", got " + got(rest, 0));
    if (select && !verb.empty()) return fail("select: unexpected " + in_quotes(verb[0]));
    if (verb.empty()) return parsed;
    const CommandVerb* known = find_verb(verb[0] == "color" ? "colour" : verb[0]);
    if (parsed.selection && known && !known->takes_selection)
        return fail(in_quotes(verb[0]) + " takes no selection (a line of its own)");
    auto command = parse_verb(line, verb);
    if (!command) return std::unexpected(command.error());
    parsed.command = std::move(*command);
    return parsed;
}

Result<std::vector<CellRef>> typed_selection(const Rig& rig, std::string_view text, std::span<const CellRef> current,
                                             const GroupMembers& groups) {
    if (auto bounded = check_length(text, kMaxCommandBytes); !bounded) return std::unexpected(bounded.error());
    const auto split = words(text);
    if (!split) return std::unexpected(split.error());
    const std::vector<std::string_view>& all = *split;
    auto parsed = parse_selection(all);
    if (!parsed) return std::unexpected(parsed.error());
    if (!parsed->selection)
        return fail(in_quotes(text) + " is not a selection such as \"101 thru 108\" or \"101-104, 201\"");
    if (parsed->words < all.size()) return fail("unexpected " + in_quotes(all[parsed->words]));
    return resolve_selection(rig, *parsed->selection, current, groups);
}

std::span<const CommandVerb> command_verbs() { return kVerbs; }

}  // namespace previs
