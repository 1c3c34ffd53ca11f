// The window's patch and hang controls: find a fixture type by manufacturer and name, add a
// count of it at the next free numbers and addresses (or typed ones), change the selection's
// type, mode, universe, address, number and name, delete it, hang it on a truss or at a point
// (by clicks in the view, see rig_view.hpp), move and turn it by typed values, and focus a light
// that no channel points (a PAR, a fixed profile) by typed pan and tilt in its look. Every edit is
// previewed as it is typed, a conflict in red with the edit's button disabled; what the panel
// decides becomes PatchPanelState::pending, which the window applies between frames.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "previs/core/rig_edit.hpp"
#include "previs/core/show.hpp"
#include "previs/io/fixture_library.hpp"

namespace previs::app {

enum class HangMode { off, truss, point };

struct PatchPanelState {
    std::filesystem::path show_dir;      // type files are relative to it
    std::vector<io::KnownType> builtin;  // io::builtin_fixture_types, read at start
    std::vector<io::KnownType> library;  // QLC+'s library and the designer's folder, listed at start
    std::string search;
    std::string picked;                      // the file (KnownType::file) of the type picked in the list
    std::optional<FixtureType> picked_type;  // that type, loaded for the preview while the show lacks it

    // Adding.
    int mode = 0;
    int count = 1;
    std::string first_number;  // empty: after the highest
    int universe = 1;
    std::string first_address;  // empty: the first gap that fits

    // The selection's patch as typed; empty fields stay as they are.
    int edit_type = -1;  // -1: unchanged; else index into the type choices
    int edit_mode = -1;  // -1: unchanged (a new type: its first mode)
    std::string edit_universe, edit_address, edit_number, edit_name;

    // Hanging.
    HangMode hang = HangMode::off;
    std::optional<glm::vec3> truss_start;  // the truss's first click
    float trim_m = 6.0f;                   // a point: this high above the clicked point
    float spacing_m = 0.5f;                // several at a point: a row this far apart
    bool labels = false;                   // fixture numbers in the view

    // What the panel asks the window for this frame.
    std::optional<RigEdit> pending;
    std::optional<std::vector<FixtureState>> pending_looks;  // the show's looks with a focus given
    std::string message;                                     // the last refusal, shown in red
};

// Lists the built-in types (an error if one does not load), QLC+'s library where it is installed
// and the GDTF and QLC+ files of `fixture_dir` (io::user_fixture_dir).
Result<void> prepare_patch_panel(PatchPanelState& state, const std::filesystem::path& show_file,
                                 const std::filesystem::path& fixture_dir = {});

// The panel's sections, inside a window the caller opened. `selection`: rig fixture indices.
// The search lists the show's types, then the built-in ones and the library's it lacks; a picked
// type's import losses are shown under the list. Adding a type the show lacks loads it into the show at once (io::add_fixture_type: rig.types,
// type_refs and gobos grow, no fixture changes), the fixtures then come as a pending edit.
void patch_sections(Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection);

// A click on the venue at `point` in a hang mode: a truss's first or second end, or a point.
// Plans the hang for the selection (pending) or says why not (message).
void hang_click(const Show& show, PatchPanelState& state, const std::vector<std::size_t>& selection,
                const glm::vec3& point);

}  // namespace previs::app
