#include "previs/core/command_line.hpp"

#include <charconv>
#include <cmath>
#include <span>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

constexpr CommandVerb kVerbs[] = {
    {"patch", "TYPE [COUNT] [at UNIVERSE.ADDRESS] [number N]", "add COUNT fixtures of TYPE (e.g. led_par)"},
    {"select", "NUMBERS", "select exactly these fixtures (101-104, 201)"},
    {"hang", "X,Y,Z X,Y,Z", "spread the selection on a truss between two points (m)"},
    {"save", "", "save the show and its cue list"},
    {"undo", "", "undo the last edit"},
    {"redo", "", "redo the edit undone"},
    {"import", "FILE.mvr", "add an MVR's fixtures and venue objects"},
    {"export", "FILE.mvr", "write the show as an MVR"},
};

// "(patch, select, ...)": what a refusal offers.
std::string verb_list() {
    std::string list = "(";
    for (const CommandVerb& v : kVerbs) list += (list.size() > 1 ? ", " : "") + std::string(v.name);
    return list + ")";
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// A whole word as an integer in [lo, hi].
std::optional<int> whole_number(std::string_view word, int lo, int hi) {
    int value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || value < lo || value > hi) return std::nullopt;
    return value;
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

}  // namespace

Result<Command> parse_command(std::string_view line) {
    if (auto bounded = check_length(line, kMaxCommandBytes); !bounded)
        return fail("command line: " + bounded.error().message);
    const std::vector<std::string_view> all = words(line);
    if (all.empty()) return fail("expected a command " + verb_list());
    const std::string_view name = all[0];
    const std::span<const std::string_view> args(all.data() + 1, all.size() - 1);
    if (name == "patch") return parse_patch(args);
    if (name == "hang") return parse_hang(args);
    if (name == "select") {
        if (args.empty()) return fail("select: expected fixture numbers such as \"101-104, 201\"");
        const std::size_t from = line.find(args.front());
        return SelectCommand{std::string(line.substr(from, line.find_last_not_of(" \t") + 1 - from))};
    }
    if (name == "import" || name == "export") {
        if (args.empty()) return fail(std::string(name) + ": expected an MVR file");
        // The rest of the line: a file name may have spaces.
        const std::size_t from = line.find(args.front());
        std::string file(line.substr(from, line.find_last_not_of(" \t") + 1 - from));
        if (name == "import") return ImportCommand{std::move(file)};
        return ExportCommand{std::move(file)};
    }
    if (name == "save" || name == "undo" || name == "redo") {
        if (!args.empty()) return fail(std::string(name) + ": unexpected " + in_quotes(args[0]));
        if (name == "save") return SaveCommand{};
        if (name == "undo") return UndoCommand{};
        return RedoCommand{};
    }
    return fail("unknown command " + in_quotes(name) + " " + verb_list());
}

std::span<const CommandVerb> command_verbs() { return kVerbs; }

}  // namespace previs
