#include "command_line_panel.hpp"
#include "previs/core/text.hpp"
#include "text_field.hpp"

#include <imgui.h>

#include <iostream>
#include <variant>

#include "previs/core/command_line.hpp"
#include "previs/core/command_run.hpp"
#include "previs/core/selection.hpp"
#include "previs/io/fixture_library.hpp"

namespace previs::app {

namespace {

// The index in show.rig.types of the type a patch names: the show's own name for it, else a type
// file (a built-in such as "led_par"), loaded into the show.
Result<std::size_t> patch_type(const std::string& name, const CommandTargets& t) {
    const Show& show = t.session.show();
    for (std::size_t i = 0; i < show.type_refs.size(); ++i)
        if (show.type_refs[i].name == name) return i;
    return io::add_fixture_type(t.session.edit_show(), name, t.rig.patch.show_dir);
}

// What a window verb did, or why not; an edit goes in at the start of the next frame (RigEditor).
Result<std::string> run_window_verb(const Command& command, std::span<const CellRef> selected,
                                    const CommandTargets& t) {
    if (const auto* patch = std::get_if<PatchCommand>(&command)) {
        const auto type = patch_type(patch->type, t);
        if (!type) return std::unexpected(type.error());
        const AddFixtures add{.type = *type,
                              .count = patch->count,
                              .first_number = patch->number,
                              .universe = patch->universe.value_or(1),
                              .first_address = patch->address,
                              .position = {0.0f, 0.0f, t.rig.patch.trim_m},
                              .spacing_m = t.rig.patch.spacing_m};
        auto edit = plan_add(t.session.show().rig, add);
        if (!edit) return std::unexpected(edit.error());
        t.rig.patch.pending = std::move(*edit);
        return "patched " + std::to_string(patch->count) + " x " + patch->type;
    }
    if (const auto* hang = std::get_if<HangCommand>(&command)) {
        const std::vector<std::size_t> selection = fixtures_of(selected);
        if (selection.empty()) return fail("hang: no fixture is selected");
        auto edit = plan_hang(t.session.show().rig, selection, hang->from, hang->to);
        if (!edit) return std::unexpected(edit.error());
        t.rig.patch.pending = std::move(*edit);
        return "hung " + std::to_string(selection.size()) + " fixtures";
    }
    if (const auto* save = std::get_if<SaveCommand>(&command)) {
        if (save->camera) return save_view_camera(t.session, *save->camera, t.view, t.now);
        // As ctrl+S: the show and its cue list.
        if (!save_show_file(t.session, t.files, t.show_panel)) return fail(t.show_panel.message);
        if (!save_cue_list(t.session, t.files, t.cues)) return fail(t.cues.message);
        return "saved " + t.files.show_file().filename().string() + " and " + t.files.cue_file().filename().string();
    }
    if (const auto* import = std::get_if<ImportCommand>(&command)) {
        if (!import_mvr_file(t.session.show(), t.files, t.show_panel, import->file)) return fail(t.show_panel.message);
        return t.show_panel.message;
    }
    if (const auto* export_ = std::get_if<ExportCommand>(&command)) {
        if (!export_mvr_file(t.session.show(), t.files, t.show_panel, export_->file)) return fail(t.show_panel.message);
        return t.show_panel.message;
    }
    if (std::holds_alternative<UndoCommand>(command)) {
        t.rig.undo = true;
        return std::string("undo");
    }
    t.rig.redo = true;
    return std::string("redo");
}

// Parses and runs `line`, leaving its answer in the state; whether it was carried out.
bool answer(CommandLineState& state, const std::string& line, const CommandTargets& targets) {
    const auto parsed = parse_command(line);
    CommandContext context{.session = targets.session,
                           .selection = targets.fixtures.selection,
                           .output = targets.output,
                           .t = targets.t,
                           .now = targets.now};
    const auto window = [&](const Command& command, std::span<const CellRef> selection) {
        return run_window_verb(command, selection, targets);
    };
    auto done = parsed ? run_command(*parsed, context, window) : std::unexpected(parsed.error());
    state.failed = !done;
    state.message = done ? *done : done.error().message;
    return bool(done);
}

// The line's answer on stdout, or on stderr when refused; whether it was carried out.
bool report(const CommandLineState& state, const std::string& line, bool done) {
    if (done) std::cout << "command " << in_quotes(line) << ": " << state.message << std::endl;
    else std::cerr << "previs: command " << in_quotes(line) << ": " << state.message << std::endl;
    return done;
}

}  // namespace

void command_line_section(CommandLineState& state, const CommandTargets& targets) {
    // Long enough for the request to reach the field (one frame, two when the focus changes window).
    constexpr int kFocusFrames = 4;
    if (ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed('L', false)) state.focusing = kFocusFrames;
    if (state.focusing > 0) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    if (text_field("##command", "101 thru 104 at 50 | fan pan -30 30 | aim line x,y,z x,y,z | record | go  (ctrl+L)",
                   state.typed, kMaxCommandBytes, ImGuiInputTextFlags_EnterReturnsTrue)) {
        const std::string line = state.typed;
        if (report(state, line, answer(state, line, targets))) state.typed.clear();
        // Ready for the next line: Return leaves the field, and until the focus is back the input
        // waits in the queue (a slow frame would otherwise give the next line's first keys, its
        // space a GO, to the window).
        ImGui::SetKeyboardFocusHere(-1);
        state.focusing = kFocusFrames;
    }
    if (ImGui::IsItemActive()) state.focusing = 0;
    else if (state.focusing > 0) --state.focusing;
    if (!state.message.empty()) {
        if (state.failed) ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 90, 255));
        ImGui::TextWrapped("%s", state.message.c_str());
        if (state.failed) ImGui::PopStyleColor();
    }
}

void run_queued_command(CommandLineState& state, const CommandTargets& targets) {
    if (state.queued.empty() || targets.rig.patch.pending || targets.rig.undo || targets.rig.redo ||
        targets.show_panel.imported)
        return;
    const std::string line = std::move(state.queued.front());
    state.queued.pop_front();
    if (!report(state, line, answer(state, line, targets))) ++state.refused_queued;
}

}  // namespace previs::app
