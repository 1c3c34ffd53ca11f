// The window's command line and `--command`, as consoles have one. A line is a selection, a
// command, or both ("101 thru 104 at 50"): the rig ("patch led_par 4 at 2.101", "hang -3,-1.5,6.4
// 3,-1.5,6.4"), values ("at full", "pan 30 tilt -20", "colour red"), fans ("fan pan -30 30"), aim
// ("aim line -3,0,0 3,0,0"), presets, groups and effects, cues ("record cue 5", "go") and files
// ("save", "import scene.mvr"). Parsed here into a CommandLine; core's executor (command_run.hpp)
// carries out the programming, the window the rig edits and the files, so typing and clicking
// cannot differ.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/param.hpp"
#include "previs/core/result.hpp"
#include "previs/core/selection.hpp"
#include "previs/core/spread.hpp"

namespace previs {

// `patch TYPE [COUNT] [at UNIVERSE.ADDRESS] [number N]`: COUNT fixtures of TYPE (the show's name
// for a type, a built-in type's file name such as "led_par", or a .gdtf, .qxf or .json file
// relative to the show's folder), from that address (default: the first gaps that fit) and fixture
// number (default: after the highest).
struct PatchCommand {
    std::string type{};
    int count = 1;
    std::optional<int> universe{};
    std::optional<int> address{};
    std::optional<int> number{};

    bool operator==(const PatchCommand&) const = default;
};

// `hang X,Y,Z X,Y,Z`: the selection spread evenly on a truss between two points (metres).
struct HangCommand {
    glm::vec3 from{0.0f};
    glm::vec3 to{0.0f};

    bool operator==(const HangCommand&) const = default;
};

// `save`: the show and its cue list. `save camera NAME`: instead, the window's view (the active
// view's camera) kept with the show as camera NAME (saved_camera.hpp); NAME is the rest of the
// line, since a camera's name may have spaces.
struct SaveCommand {
    std::optional<std::string> camera{};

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

// One value a line sets on the selection: `number` for Dimmer (0..1; typed as a percent, "at 50",
// "at full", "at out"), a hazer's Haze1 and Fan1 (0..1, typed as percents: "haze 60 fan 50"), Pan,
// Tilt, Zoom (degrees), Focus1, Iris, Frost1 (0..1); a wheel's indexed rotation (Gobo1Pos,
// Gobo2Pos, Prism1Pos: "gobo rotate 30") with its spin in `rate` ("gobo spin -4", rpm); a wheel slot
// for Color, Gobo1, Gobo2 and Prism1, by number (`slot`, 0 = open) or by the slot's name
// (`slot_name`, "red", "Star"), a gobo's shake in `rate` ("gobo 3 shake 2", Hz); a colour filter for
// Color (`rgb`, "colour 1,0.5,0"); the shutter's `mode` ("shutter open", "shutter closed") or its
// strobe ("strobe 12", Hz in `rate`). What a word leaves out is as a cue file's value leaves it: a
// slot without shake does not shake, a spin starts from rotation 0.
struct ValueSet {
    Param param = Param::Dimmer;
    float number = 0.0f;
    std::optional<int> slot{};
    std::string slot_name{};
    std::optional<glm::vec3> rgb{};
    float rate = 0.0f;
    ShutterMode mode = ShutterMode::open;

    bool operator==(const ValueSet&) const = default;
};

// "at 50 pan 30 colour red": values in the programmer of every selected fixture.
struct ValuesCommand {
    std::vector<ValueSet> values;

    bool operator==(const ValuesCommand&) const = default;
};

// "fan pan -30 30 [centre|mirror]": Pan, Tilt, Zoom, Dimmer, Focus1, Iris or Frost1 spread from
// `from` to `to` over the selection in its order (fan_values).
struct FanCommand {
    Param param = Param::Pan;
    float from = 0.0f;
    float to = 0.0f;
    FanShape shape = FanShape::linear;

    bool operator==(const FanCommand&) const = default;
};

// "aim at X,Y,Z": every selected fixture at the point; "aim line A B": each at its own point along
// the line (points_along_line); "aim area A B": over the rectangle (points_over_area); "aim under":
// each at the floor point (z = 0) straight under it.
enum class AimShape : std::uint8_t { point, line, area, under };
struct AimCommand {
    AimShape shape = AimShape::point;
    glm::vec3 a{0.0f};
    glm::vec3 b{0.0f};

    bool operator==(const AimCommand&) const = default;
};

// "at position 3": preset 3 of a feature applied to the selection.
struct PresetCommand {
    std::string feature;
    int number = 0;

    bool operator==(const PresetCommand&) const = default;
};
// "store colour 2": the selection's programmer values of a feature stored as its preset 2.
struct StorePresetCommand {
    std::string feature;
    int number = 0;

    bool operator==(const StorePresetCommand&) const = default;
};
// "store group 2": the selection, in its order, stored as group 2.
struct StoreGroupCommand {
    int number = 0;

    bool operator==(const StoreGroupCommand&) const = default;
};
// "effect circle size 20 rate 0.5 spread 360": the words after "effect", for the effects engine's
// parser (parse_effect).
struct EffectCommand {
    std::vector<std::string> words;

    bool operator==(const EffectCommand&) const = default;
};

// A cue's times and label, as `record` and `cue` take them after the cue's number: "fade 3 delay 1
// follow 2 position fade 2.5 colour delay 1 label warm wash". A group's word (position, colour,
// beam, intensity) opens its times: the fade and delay after it are that group's, and what it leaves
// out is the cue's, as in a cue file's "times". "follow off" removes a follow; "stop effect 1,2"
// gives the effects the cue stops; "label" takes the rest of the line. Seconds are 0..86400, as cue
// files bound them. Unset: what the cue has (a new cue: a 3 s fade, no delay, no follow, no label).
// The words a cue's time groups go by, in ParamGroup's order.
inline constexpr std::array<std::string_view, 4> kTimeGroupWords{"position", "colour", "beam", "intensity"};

struct CueEdit {
    std::optional<double> fade_s{};
    std::optional<double> delay_s{};
    std::optional<std::optional<double>> follow_s{};      // set: the follow, or none for "follow off"
    std::array<std::optional<double>, 4> group_fade_s{};  // by ParamGroup
    std::array<std::optional<double>, 4> group_delay_s{};
    std::optional<std::vector<int>> stop_effects{};
    std::optional<std::string> label{};

    bool empty() const { return *this == CueEdit{}; }
    bool operator==(const CueEdit&) const = default;
};

// "record", "record 5", "record cue 5 fade 2 label ...": the programmer into a new cue (none: the
// next number), with the times and label given.
struct RecordCommand {
    std::optional<CueNumber> cue{};
    CueEdit edit{};

    bool operator==(const RecordCommand&) const = default;
};
// "cue 5 fade 3 label ballyhoo": an existing cue's times and label changed.
struct CueCommand {
    CueNumber cue;
    CueEdit edit;

    bool operator==(const CueCommand&) const = default;
};
// "update": the programmer merged into the current cue.
struct UpdateCommand {
    bool operator==(const UpdateCommand&) const = default;
};
// "goto 3", "goto cue 3".
struct GotoCommand {
    CueNumber cue;

    bool operator==(const GotoCommand&) const = default;
};
// "go", "back", "release": as the cue panel's buttons.
struct GoCommand {
    bool operator==(const GoCommand&) const = default;
};
struct BackCommand {
    bool operator==(const BackCommand&) const = default;
};
struct ReleaseCommand {
    bool operator==(const ReleaseCommand&) const = default;
};
// "clear": the programmer emptied (every fixture back to playback, the network and the show).
struct ClearCommand {
    bool operator==(const ClearCommand&) const = default;
};

using Command = std::variant<PatchCommand, HangCommand, SaveCommand, UndoCommand, RedoCommand, ImportCommand,
                             ExportCommand, ValuesCommand, FanCommand, AimCommand, PresetCommand, StorePresetCommand,
                             StoreGroupCommand, EffectCommand, RecordCommand, CueCommand, UpdateCommand, GotoCommand,
                             GoCommand, BackCommand, ReleaseCommand, ClearCommand>;

// What a line says: a selection ("101 thru 104", "+ 105", "select 101-104, 201"), a command, or a
// selection and what to do with it ("101 thru 104 fan pan -30 30"); at least one of the two.
struct CommandLine {
    std::optional<SelectionExpr> selection{};
    std::optional<Command> command{};

    bool operator==(const CommandLine&) const = default;
};

// A verb of the command line, as the window's help lists it and a refusal names it.
struct CommandVerb {
    std::string_view name;
    std::string_view usage;  // the words it takes
    std::string_view does;
    bool takes_selection = false;  // a selection may come before it on the line
};
// Every verb parse_command knows, in the order a refusal lists them.
std::span<const CommandVerb> command_verbs();

// What `line` says, or why it is nothing, in one line naming the word it could not take:
// `unknown command "jump" (patch, select, ...)`, `patch: expected a fixture count 1..1000, got
// "x"`, `fan: expected a shape (centre, mirror), got "wide"`. Numbers are bounded as a show file
// bounds them (counts 1..1000, universes 1..63999, addresses 1..512, fixture numbers 1..999999,
// coordinates within +-1000 m); a line holds at most kMaxCommandBytes, a type name kMaxNameBytes
// (text.hpp); a keyword given twice ("at 1.1 at 2.1", "pan 1 pan 2") is refused. A selection
// before a verb that takes none ("101 go") is refused.
Result<CommandLine> parse_command(std::string_view line);

// A selection typed in a field of its own (the Fixtures panel's, --select): `text` as a line's
// selection ("101 thru 104", "101-104, 201", "+ 105") made of `current`, refused as one is.
Result<std::vector<CellRef>> typed_selection(const Rig& rig, std::string_view text, std::span<const CellRef> current,
                                             const GroupMembers& groups = {});

}  // namespace previs
