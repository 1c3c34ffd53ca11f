// The window's command line, as consoles have one: a typed line builds the rig as the Patch panel
// does ("patch led_par 4 at 2.101", "select 301-304", "hang -3,-1.5,6.4 3,-1.5,6.4", "save",
// "undo", "redo", "import scene.mvr", "export scene.mvr"). Parsed here into a command; the window carries it out through the same rig
// edits and saves as its panels, so typing and clicking cannot differ.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "previs/core/result.hpp"

namespace previs {

// `patch TYPE [COUNT] [at UNIVERSE.ADDRESS] [number N]`: COUNT fixtures of TYPE (the show's name
// for a type, or a built-in type's file name such as "led_par"), from that address (default: the
// first gaps that fit) and fixture number (default: after the highest).
struct PatchCommand {
    std::string type{};
    int count = 1;
    std::optional<int> universe{};
    std::optional<int> address{};
    std::optional<int> number{};

    bool operator==(const PatchCommand&) const = default;
};

// `select NUMBERS`: exactly these fixtures ("101-104, 201").
struct SelectCommand {
    std::string numbers;

    bool operator==(const SelectCommand&) const = default;
};

// `hang X,Y,Z X,Y,Z`: the selection spread evenly on a truss between two points (metres).
struct HangCommand {
    glm::vec3 from{0.0f};
    glm::vec3 to{0.0f};

    bool operator==(const HangCommand&) const = default;
};

struct SaveCommand {
    bool operator==(const SaveCommand&) const = default;
};
struct UndoCommand {
    bool operator==(const UndoCommand&) const = default;
};
struct RedoCommand {
    bool operator==(const RedoCommand&) const = default;
};

// `import FILE.mvr`, `export FILE.mvr`: an MVR's fixtures and venue objects added to the show, or
// the show's rig and venue written as one (as the Show panel's buttons). FILE is the rest of the
// line, relative to the show's folder.
struct ImportCommand {
    std::string file;

    bool operator==(const ImportCommand&) const = default;
};
struct ExportCommand {
    std::string file;

    bool operator==(const ExportCommand&) const = default;
};

using Command = std::variant<PatchCommand, SelectCommand, HangCommand, SaveCommand, UndoCommand, RedoCommand,
                             ImportCommand, ExportCommand>;

// A verb of the command line, as the window's help lists it and a refusal names it.
struct CommandVerb {
    std::string_view name;
    std::string_view usage;  // the words it takes
    std::string_view does;
};
// Every verb parse_command knows, in the order a refusal lists them.
std::span<const CommandVerb> command_verbs();

// The command `line` says, or why it is none: `unknown command "jump" (patch, select, hang,
// save, undo, redo, import, export)`, `patch: expected a fixture count, got "x"`. Numbers are bounded as a show
// file bounds them (counts 1..1000, universes 1..63999, addresses 1..512, fixture numbers
// 1..999999, coordinates within +-1000 m); a line holds at most kMaxCommandBytes, a type name
// kMaxNameBytes (text.hpp); a keyword given twice ("at 1.1 at 2.1") is refused.
Result<Command> parse_command(std::string_view line);

}  // namespace previs
