// The interactive window: the GLFW + Dear ImGui loop (as examples/example_glfw_opengl3), a free
// camera, and a panel with the cameras, the view mode and the network (the Fixtures panel sets
// the lights).
#include <epoxy/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <span>
#include <vector>

#include "failure.hpp"
#include "camera_presets_panel.hpp"
#include "command_line_panel.hpp"
#include "previs/core/selection.hpp"
#include "commands.hpp"
#include "cue_panel.hpp"
#include "dmx_input_panel.hpp"
#include "fixture_panel.hpp"
#include "help_panel.hpp"
#include "panel_digest.hpp"
#include "previs/core/orbit_camera.hpp"
#include "previs/core/panel_refresh.hpp"
#include "previs/control/network.hpp"
#include "previs/core/show_session.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/session_files.hpp"
#include "previs/io/show_save_as.hpp"
#include "show_panel.hpp"
#include "window_layout.hpp"
#include "group_panel.hpp"
#include "preset_panel.hpp"
#include "previs/render/renderer.hpp"
#include "previs/render/window_canvas.hpp"
#include "previs/render/window_context.hpp"
#include "rig_view.hpp"
#include "window_font.hpp"
#include "window_input.hpp"
#include "window_view.hpp"
#include "previs/bench/window_bench.hpp"

namespace previs::app {

namespace {

// A labelled divider (ImGui 1.86 has no SeparatorText).
void section(const char* label) {
    ImGui::Spacing();
    ImGui::Separator();
    ImGui::TextUnformatted(label);
}

// Drags move the camera; a left click (pressed and released in place) meters the light there
// (in meter mode or with alt), hangs the selection when hanging, else picks a fixture or, when
// aiming, the point on stage the selection aims at.
// Only the first view meters (the renderer's scene target holds the view drawn last, the first).
void handle_mouse(OrbitCamera& orbit, const Show& show, Stage& stage, Stage::Time now, FixturePanelState& fixtures,
                  RigEditor& rig, ExposureState& exposure, const ViewRect& view, bool meters) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse || !view.contains({io.MouseClickedPos[0].x, io.MouseClickedPos[0].y})) return;
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
        // The meter reads the scene target, which is the view's size: pixels from its top left.
        const glm::vec2 in_view = glm::vec2(io.MousePos.x, io.MousePos.y) - view.origin;
        const glm::ivec2 pixel(in_view.x * io.DisplayFramebufferScale.x, in_view.y * io.DisplayFramebufferScale.y);
        if (meters && meter_click(exposure, pixel, io.KeyAlt)) return;
        const glm::vec2 ndc = view.ndc({io.MousePos.x, io.MousePos.y});
        const Ray ray = camera_ray(orbit.camera(), view.size.x / view.size.y, ndc);
        if (rig_click(show, rig, fixtures, ray) || fixture_click(show, stage, now, fixtures, ray, io.KeyCtrl)) return;
    }
    const float height = view.size.y;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) orbit.orbit(io.MouseDelta.x * 0.3f, io.MouseDelta.y * 0.3f);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
        orbit.pan(io.MouseDelta.x / height, io.MouseDelta.y / height);
    if (io.MouseWheel != 0.0f) orbit.dolly(io.MouseWheel);
}

// Requests per second, over the last second or so.
struct RequestRate {
    std::chrono::steady_clock::time_point since{};
    std::uint64_t requests = 0;
    double per_second = 0.0;

    void update(std::uint64_t total, std::chrono::steady_clock::time_point now) {
        const double dt = std::chrono::duration<double>(now - since).count();
        if (since != std::chrono::steady_clock::time_point{} && dt < 1.0) return;
        if (since != std::chrono::steady_clock::time_point{}) per_second = double(total - requests) / dt;
        since = now;
        requests = total;
    }
};

// Panel state, kept apart from the show it edits.
struct PanelState {
    gl::ViewMode view = gl::ViewMode::lit;
    ViewQuality quality = ViewQuality::adaptive;
    int views = 1;   // 1, 2 side by side, 4
    int active = 0;  // the view the camera presets and the field of view act on: the last clicked
    int debug_spot = 0;
    float frame_ms = 0.0f;  // every frame's, smoothed
    // What the status line shows, and since when.
    float shown_frame_ms = 0.0f;
    ViewStatus shown_view;
    std::chrono::steady_clock::time_point status_at{};
    RequestRate rate;
};

// Per universe written (by any protocol), the time since its last write and whether the stage
// counts it as silent.
void universe_ages(std::span<const Universe> universes, const Stage& stage) {
    const auto now = std::chrono::steady_clock::now();
    const double timeout = stage.settings().network_timeout.count();
    const char* silent = stage.settings().on_silence == Silence::hold ? "silent, held" : "silent, released";
    for (std::size_t u = 0; u < universes.size(); ++u) {
        if (universes[u].updated == std::chrono::steady_clock::time_point{}) continue;
        const double ago = std::chrono::duration<double>(now - universes[u].updated).count();
        ImGui::Text("universe %zu: %.1f s ago%s%s", u + 1, ago, ago > timeout ? ", " : "", ago > timeout ? silent : "");
    }
}

// Art-Net and sACN (dmx_input_section); then the Modbus listening address or "off", the peers,
// the request rate, refusals by kind, the idle peers closed; and per universe written the time
// since its last write (and whether the stage counts it as silent).
void network_section(const control::Server* server, const control::NetInput* input, std::span<const Universe> universes,
                     const Stage& stage, RequestRate& rate) {
    section("Network");
    dmx_input_section(input);
    if (!server) {
        ImGui::TextUnformatted("Modbus TCP: off");
        universe_ages(universes, stage);
        return;
    }
    const control::ServerStats stats = server->stats();
    const auto now = std::chrono::steady_clock::now();
    rate.update(stats.requests, now);
    ImGui::Text("listening on %s", server->address().c_str());
    ImGui::Text("%d peers, %.0f requests/s, %llu served", stats.clients, rate.per_second,
                static_cast<unsigned long long>(stats.requests));
    for (const std::string& peer : stats.peers) ImGui::BulletText("%s", peer.c_str());
    using count = unsigned long long;
    if (stats.refused() > 0)
        ImGui::TextWrapped(
            "refused: address %llu, value %llu, function %llu, malformed %llu, not allowed %llu, "
            "table full %llu, out of descriptors %llu",
            count(stats.refused_address), count(stats.refused_value), count(stats.refused_function),
            count(stats.malformed), count(stats.not_allowed), count(stats.full), count(stats.shed));
    else ImGui::TextUnformatted("refused: none");
    ImGui::TextWrapped("idle timeout %g s: %llu closed, %llu evicted",
                       std::chrono::duration<double>(server->idle_timeout()).count(), count(stats.idle_closed),
                       count(stats.evicted));
    if (stats.accept_backoffs > 0)
        ImGui::TextWrapped("out of file descriptors: the listener rested %llu times", count(stats.accept_backoffs));
    universe_ages(universes, stage);
}

// The status line: every frame's time (what the panels cost when the view is kept), the last
// frame that drew the view and the scale it drew at.
void status_line(PanelState& state, const ViewStatus& view) {
    // Refreshed twice a second: figures changing every frame would repaint the panels every frame.
    const auto now = std::chrono::steady_clock::now();
    if (now - state.status_at > std::chrono::milliseconds(500)) {
        state.status_at = now;
        state.shown_frame_ms = state.frame_ms;
        state.shown_view = view;
    }
    const float ms = state.shown_frame_ms;
    ImGui::Text("%.1f ms / frame (%.0f fps)", ms, ms > 0 ? 1000.0f / ms : 0.0f);
    ImGui::Text("view %.1f ms at scale %.2f", state.shown_view.frame_ms, state.shown_view.scale);
}

// The render scale while things move: adaptive (lower to hold the frame time, full when still),
// always full, always fast.
void quality_control(ViewQuality& quality) {
    ImGui::PushID("quality");
    ImGui::TextUnformatted("quality");
    for (ViewQuality q : {ViewQuality::adaptive, ViewQuality::full, ViewQuality::fast}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(std::string(view_quality_name(q)).c_str(), quality == q)) quality = q;
    }
    ImGui::PopID();
}

// How many views, each with its own camera.
void views_control(PanelState& state) {
    ImGui::PushID("views");
    ImGui::TextUnformatted("views");
    for (int n : {1, 2, 4}) {
        ImGui::SameLine();
        if (ImGui::RadioButton(std::to_string(n).c_str(), state.views == n)) state.views = n;
    }
    ImGui::PopID();
    state.active = std::min(state.active, state.views - 1);
}

void panel(ShowSession& session, PanelState& state, CameraPresetsState& presets, const ViewStatus& view_status,
           OrbitCamera& orbit, const std::string& renderer_name, const control::Network& network,
           std::span<const Universe> universes, Stage::Time now) {
    const Show& show = session.show();
    status_line(state, view_status);
    ImGui::TextDisabled("%s", renderer_name.c_str());
    if (state.views > 1) section(("Camera of view " + std::to_string(state.active + 1) + " (click a view)").c_str());
    else section("Camera");
    camera_presets(session, presets, orbit, now);
    ImGui::SliderFloat("field of view", &orbit.fov_deg, 10.0f, 90.0f, "%.0f deg");
    section("View");
    // Its own ID space: the "haze" mode beside the Show section's "haze" checkbox.
    ImGui::PushID("view mode");
    for (gl::ViewMode mode :
         {gl::ViewMode::lit, gl::ViewMode::uv, gl::ViewMode::gobo, gl::ViewMode::clip, gl::ViewMode::haze}) {
        if (ImGui::RadioButton(std::string(gl::view_mode_name(mode)).c_str(), state.view == mode)) state.view = mode;
        ImGui::SameLine();
    }
    ImGui::PopID();
    ImGui::NewLine();
    quality_control(state.quality);
    views_control(state);
    // The projection views pick among the spots the renderer gets: one per fixture, in rig order.
    // The haze view, as the lit one, shows them all.
    const std::size_t spot_count = show.rig.fixtures.size();
    const bool one_spot = state.view != gl::ViewMode::lit && state.view != gl::ViewMode::haze;
    if (one_spot && spot_count > 0) {
        const std::size_t i = std::min(std::size_t(state.debug_spot), spot_count - 1);
        ImGui::SliderInt("of fixture", &state.debug_spot, 0, int(spot_count) - 1, show.rig.fixtures[i].name.c_str());
    }
    network_section(network.server(), network.input(), universes, session.stage(), state.rate);
}

// One of the 3D views: its camera and its kept picture (with its render scale).
struct ViewPane {
    OrbitCamera orbit;
    WindowView picture;
};
constexpr int kMaxViews = 4;

// The views start at the show's cameras in turn.
std::array<ViewPane, kMaxViews> first_panes(const std::vector<Camera>& cameras) {
    std::array<ViewPane, kMaxViews> panes;
    for (std::size_t k = 0; k < panes.size(); ++k) panes[k].orbit = OrbitCamera::from(cameras[k % cameras.size()]);
    return panes;
}

// Everything the window keeps from frame to frame: the session and its files, the network, the
// renderer, and the panels' states.
struct Window {
    Window(ShowSession session_, io::SessionFiles files_, control::Network network_, gl::Renderer renderer_)
        : session(std::move(session_)),
          files(std::move(files_)),
          network(std::move(network_)),
          renderer(std::move(renderer_)),
          panes(first_panes(session.show().cameras())) {}

    ShowSession session;
    io::SessionFiles files;
    control::Network network;
    gl::Renderer renderer;
    std::string renderer_name = gl::info().renderer;
    std::array<ViewPane, kMaxViews> panes;
    bool scene_is_first_view = false;  // the renderer's scene target holds the first view's picture
    PanelDigest panel_digest;          // the panels as last painted
    PanelDigest overlay_digest;        // the overlay over the views as last painted
    gl::WindowCanvas canvas;           // the window's picture, kept: the panels painted only when they change
    PanelState panel;
    CameraPresetsState camera_presets;
    HelpState help;
    FixturePanelState fixtures;
    GroupPanelState groups;
    PresetPanelState presets;
    ShowPanelState show_panel;
    CuePanelState cues;
    std::optional<std::filesystem::path> cue_recovery;  // offered once the show's prompt is settled
    RigEditor rig;
    CommandLineState command_line;
    InputQueue input;                       // GLFW's events, a frame's worth at a time
    std::uint64_t presses_seen = 0;         // key, button and wheel events handed to ImGui (not characters)
    bool antialias = true;                  // the still views gather samples (not a screenshot's)
    std::optional<Stage::Time> last_input;  // the last frame with input (anti-aliasing waits for rest)
    PanelRefresh panel_refresh;
    WindowLayout layout;
    std::vector<Universe> universes;  // the network's, this frame
};

// What can be wrong with the request, found before the window opens: the screenshot's format,
// the show and its cue list, the network's options.
Result<io::OpenedShow> open_window_show(const WindowOptions& options) {
    if (!options.screenshot.empty())
        if (auto encoding = io::encoding_for(options.screenshot); !encoding) return std::unexpected(encoding.error());
    auto opened = io::open_show(options.show, options.cues, true);
    if (!opened) return std::unexpected(opened.error());
    if (options.ev) opened->show.exposure_ev100 = *options.ev;
    // Names that mean the same from every folder: a save as changes where the show is, not what
    // its history holds.
    opened->show = io::with_absolute_names(std::move(opened->show), options.show);
    if (auto checked = control::network_server_options(options.network); !checked)
        return std::unexpected(checked.error());
    if (auto checked = control::network_input_options(options.network, opened->show.dmx_input); !checked)
        return std::unexpected(checked.error());
    return opened;
}

// The window's state for the opened show, once its GL context is current; a failure is the one
// line to print.
Result<std::unique_ptr<Window>> open_window(const WindowOptions& options, io::OpenedShow opened, Stage::Time now) {
    auto renderer = gl::Renderer::create();
    if (!renderer) return std::unexpected(renderer.error());
    renderer->load(opened.show);
    // The window serves the same network as `previs serve`; a port in use costs only the network.
    auto network =
        control::Network::start(options.network, opened.show.dmx_input, control::Network::Start::best_effort);
    if (!network) return std::unexpected(network.error());
    ShowSession session(std::move(opened.show), std::move(opened.cues), control::stage_settings(options.network), now);
    auto w = std::make_unique<Window>(std::move(session), std::move(opened.files), std::move(*network),
                                      std::move(*renderer));
    const Show& show = w->session.show();
    prepare_fixture_panel(w->fixtures, show);
    if (!options.select.empty())
        if (auto selected = select_fixtures(show, w->fixtures, options.select); !selected)
            return fail("--select: " + selected.error().message);
    // The show's recovery is offered first (both are modals); the cue list's once it is settled.
    w->show_panel = open_show_panel(options.show, w->files);
    for (const std::string& note : opened.notes) w->show_panel.message += "; " + note;
    w->cue_recovery = io::newer_autosave(w->files.cue_file());
    if (auto prepared = prepare_patch_panel(w->rig.patch, options.show, options.fixture_dir); !prepared)
        return std::unexpected(prepared.error());
    w->command_line.queued.assign(options.commands.begin(), options.commands.end());
    for (const std::string& line : w->network.started()) std::cout << line << std::endl;
    for (const std::string& line : w->network.warnings()) std::cerr << "previs: " << line << "\n";
    if (options.go) w->session.playback().go(0.0);
    // A screenshot is the picture at full resolution and one sample, as a headless render is.
    if (!options.screenshot.empty()) {
        w->panel.quality = ViewQuality::full;
        w->antialias = false;
    }
    return w;
}

// What every holder of something built on the show does after a change: the renderer and the
// gobo thumbnails reloaded, the selection following the fixtures.
void react(Window& w, const SessionChange& change) {
    if (change.reopened) w.cues.selected.reset();
    // Fixtures new to the rig (patched, retyped, brought back) become the selection, to hang or set next.
    std::vector<CellRef> selection = change.reopened ? std::vector<CellRef>{}
                                     : change.rig    ? follow_rig(w.fixtures.selection, change.previous, true)
                                                     : w.fixtures.selection;
    if (change.reload()) {
        w.renderer.load(w.session.show());
        for (ViewPane& pane : w.panes) ++pane.picture.loads;
        prepare_fixture_panel(w.fixtures, w.session.show());
    }
    w.fixtures.selection = std::move(selection);
}

CommandTargets targets(Window& w, const Frame& frame, double time_s, Stage::Time now) {
    return {w.session, w.files,        w.rig,  w.fixtures, w.show_panel,
            w.cues,    frame.playback, time_s, now,        w.panes[std::size_t(w.panel.active)].orbit.camera()};
}

// Before anything reads the rig: an imported MVR, then an edit, an undo or a redo, put in; then
// the network read and the frame stepped. Playback, spin, shake and strobe run on the window's
// clock; the network's coils drive the same playback as the panel (SNAPSHOT means nothing here).
// The panels change the programmer and playback after the step: the next frame shows it.
Frame step_window(Window& w, double time_s, Stage::Time now) {
    if (auto imported = std::exchange(w.show_panel.imported, std::nullopt)) {
        if (auto change = w.session.import(std::move(*imported), now)) react(w, *change);
        else w.show_panel.message = change.error().message;
    }
    react(w, edit_rig(w.session, w.rig, now));
    control::NetworkFrame in = w.network.poll();
    w.universes = std::move(in.universes);
    return w.session.frame({.presses = in.presses,
                            .universes = w.universes,
                            .time_s = time_s,
                            .now = now,
                            .instant = w.fixtures.instant_moves});
}

// The panels around the view, the clicks in it and the queued command lines.
void draw_panels(Window& w, const Frame& frame, double time_s, Stage::Time now) {
    Show& show = w.session.edit_show();
    if (w.layout.begin(Dock::left, "previs")) {
        help_button(w.help);
        ImGui::SameLine();
        ViewPane& active = w.panes[std::size_t(w.panel.active)];
        panel(w.session, w.panel, w.camera_presets, active.picture.status(), active.orbit, w.renderer_name, w.network,
              w.universes, now);
        section("Show");
        show_panel(w.session, w.files, w.show_panel, frame.atmosphere, now);
        w.rig.patch.show_dir = w.files.show_file().parent_path();  // after a save as, the new folder
        section("Command");
        command_line_section(w.command_line, targets(w, frame, time_s, now));
    } else {
        w.command_line.focusing = 0;  // no field to wait for: the input flows on
    }
    ImGui::End();
    if (w.layout.begin(Dock::right, "Rig")) {
        if (ImGui::BeginTabBar("rig")) {
            if (ImGui::BeginTabItem("Fixtures")) {
                fixture_panel(show, w.session.stage(), now, w.fixtures);
                ImGui::EndTabItem();
            }
            if (ImGui::BeginTabItem("Patch")) {
                rig_panel(w.session, w.rig, w.fixtures);
                ImGui::EndTabItem();
            }
            if (ImGui::BeginTabItem("Groups")) {
                group_panel(w.session, w.fixtures, w.groups, now);
                ImGui::EndTabItem();
            }
            if (ImGui::BeginTabItem("Presets")) {
                preset_panel(w.session, w.fixtures, w.presets, now);
                ImGui::EndTabItem();
            }
            ImGui::EndTabBar();
        }
    }
    ImGui::End();
    if (!w.show_panel.recovery && w.cue_recovery) w.cues.recovery = std::exchange(w.cue_recovery, std::nullopt);
    cue_panel(w.session, w.files, w.cues, frame.playback, time_s, now, w.layout);
    help_window(w.help);
    const std::vector<ViewRect> views = split_view(w.layout.view(), w.panel.views);
    const ImGuiIO& io = ImGui::GetIO();
    for (std::size_t k = 0; k < views.size(); ++k) {
        ViewPane& pane = w.panes[k];
        if (!io.WantCaptureMouse && views[k].contains({io.MouseClickedPos[0].x, io.MouseClickedPos[0].y}) &&
            (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right)))
            w.panel.active = int(k);
        handle_mouse(pane.orbit, show, w.session.stage(), now, w.fixtures, w.rig, w.show_panel.exposure, views[k],
                     k == 0);
        rig_overlay(show, w.rig, w.fixtures, pane.orbit.camera(), views[k]);
    }
    if (auto saved = w.session.autosave(w.files, now); !saved) w.show_panel.message = saved.error().message;
    run_queued_command(w.command_line, targets(w, frame, time_s, now));
}

// A recovered show replaces the one opened, with everything built on its rig; the cue list (not
// edited yet: the prompt comes first) is read again against the recovered rig.
void offer_recovery(Window& w, Stage::Time now) {
    std::optional<CueList> cues;
    auto recovered = show_recovery_prompt(w.show_panel, w.files, [&](const Show& candidate) -> Result<void> {
        if (!std::filesystem::exists(w.files.cue_file())) return {};
        auto list = io::load_cues(w.files.cue_file(), candidate.rig, candidate.presets);
        if (!list) return fail("the cue list does not fit the recovered rig: " + list.error().message);
        cues = std::move(*list);
        return {};
    });
    if (recovered) react(w, w.session.recover(std::move(*recovered), std::move(cues), now));
}

// The views' kept pictures into their rectangles of the canvas, inside `area` (ImGui's
// coordinates), which is cleared first (the gaps between the views).
void present_views(Window& w, const std::vector<ViewRect>& views, glm::vec2 display, glm::ivec2 size,
                   const ViewRect& area) {
    const PixelRect inside = framebuffer_rect(area, display, size);
    glBindFramebuffer(GL_FRAMEBUFFER, w.canvas.framebuffer());
    glEnable(GL_SCISSOR_TEST);
    glScissor(inside.origin.x, inside.origin.y, std::max(inside.size.x, 0), std::max(inside.size.y, 0));
    glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (std::size_t k = 0; k < views.size(); ++k)
        w.panes[k].picture.present(framebuffer_rect(views[k], display, size), w.canvas.framebuffer());
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, w.canvas.framebuffer());
    glViewport(0, 0, size.x, size.y);
}

// The overlay (the rig's markers, ImGui's background list) over the views alone: drawn with the
// panels it lies behind them, so here it is clipped to the views' area.
void paint_overlay(const ImDrawList& overlay, const ViewRect& area) {
    if (overlay.CmdBuffer.empty() || overlay.IdxBuffer.empty()) return;
    ImDrawList* clipped = overlay.CloneOutput();
    for (ImDrawCmd& cmd : clipped->CmdBuffer) {
        cmd.ClipRect.x = std::max(cmd.ClipRect.x, area.origin.x);
        cmd.ClipRect.y = std::max(cmd.ClipRect.y, area.origin.y);
        cmd.ClipRect.z = std::min(cmd.ClipRect.z, area.origin.x + area.size.x);
        cmd.ClipRect.w = std::min(cmd.ClipRect.w, area.origin.y + area.size.y);
    }
    ImDrawData data = *ImGui::GetDrawData();
    ImDrawList* lists[] = {clipped};
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.TotalVtxCount = clipped->VtxBuffer.Size;
    data.TotalIdxCount = clipped->IdxBuffer.Size;
    ImGui_ImplOpenGL3_RenderDrawData(&data);
    IM_DELETE(clipped);
}

// The 3D view in its rectangle of the framebuffer (drawn again only when what it shows changed),
// then the panels over it; the auto exposure and the meter read from what was drawn. The canvas
// keeps the panels: when only the views or their overlay changed, and no panel floats over them,
// only the views are painted again. Returns whether anything was painted: not when neither the
// views nor the panels changed (nor `repaint` asks for it), the window's framebuffer then
// keeping its last picture.
bool draw_view(Window& w, const Frame& frame, glm::ivec2 size, Stage::Time now, bool repaint) {
    const Show& show = w.session.show();
    const gl::FrameSettings settings{.view = w.panel.view,
                                     .debug_spot = std::size_t(w.panel.debug_spot),
                                     .exposure_ev100 = w.show_panel.exposure.automatic.exposure(),
                                     .atmosphere = frame_air(w.show_panel.haze, frame.atmosphere)};
    const std::vector<ViewRect> views = split_view(w.layout.view(), w.panel.views);
    const glm::vec2 display(ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y);
    // The first view last, so that the renderer's scene target, which the meter and the
    // automatic exposure read, is its picture.
    bool any_drawn = false, first_ok = false, sampling = false;
    for (std::size_t k = views.size(); k-- > 0;) {
        const PixelRect pixels = framebuffer_rect(views[k], display, size);
        if (pixels.size.x <= 0 || pixels.size.y <= 0) continue;
        WindowView& picture = w.panes[k].picture;
        picture.quality = w.panel.quality;
        picture.antialias = w.antialias;
        const auto drawn = picture.draw(w.renderer, show, frame.spots, w.panes[k].orbit.camera(), settings, pixels, now,
                                        w.last_input, !sampling);
        sampling |= picture.sampling();                            // the renderer keeps one sum: the other views wait
        if (!drawn) w.show_panel.message = drawn.error().message;  // nothing drawn: nothing to meter
        any_drawn |= drawn && *drawn;
        if (k == 0 && drawn) {
            first_ok = true;
            if (*drawn) w.scene_is_first_view = true;
        } else if (drawn && *drawn) {
            w.scene_is_first_view = false;  // until the first view draws again, after it
        }
    }
    if (first_ok && w.scene_is_first_view)
        after_frame(w.show_panel.exposure, w.renderer, show, w.panel.view == gl::ViewMode::lit,
                    std::min(ImGui::GetIO().DeltaTime, 0.1f), w.panes[0].picture.picture_scale());
    const ImDrawData& panels = *ImGui::GetDrawData();
    const ImDrawList* overlay = ImGui::GetBackgroundDrawList();
    const bool panels_changed = w.panel_digest.changed(panels, overlay);
    const bool overlay_changed = w.overlay_digest.changed(*overlay);
    if (!any_drawn && !panels_changed && !overlay_changed && !repaint && !w.panel_refresh.stale()) return false;
    const bool fresh = w.canvas.begin(size);
    const ViewRect area = unfringed(w.layout.view(), display);
    // The panels' live figures (a fade's progress, the fixtures' values) are painted ten times a
    // second while the views move; a panel over a view is painted with it.
    const bool must = fresh || repaint || draws_into(panels, overlay, area);
    if (must) w.panel_refresh.painted(now);
    if (must || w.panel_refresh.paint(now, panels_changed, any_drawn, w.last_input)) {
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        present_views(w, views, display, size, w.layout.view());
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    } else {
        // The panels are as painted: only the views again, and the overlay over them.
        present_views(w, views, display, size, area);
        paint_overlay(*overlay, area);
    }
    w.canvas.show();
    return true;
}

// When the window closes: unsaved changes go into the autosaves (the next start offers them), and
// the exit says whether every --command line ran.
int close_window(Window& w, int exit_code) {
    if (auto saved = w.session.autosave(w.files, std::chrono::steady_clock::now(), true); !saved)
        std::cerr << "previs: " << saved.error().message << "\n";
    if (w.command_line.refused_queued > 0) return EXIT_FAILURE;  // its line is on stderr; the rest did not run
    if (!w.command_line.queued.empty())
        exit_code = failure("the window closed before " + std::to_string(w.command_line.queued.size()) +
                            " --command lines ran (give more --frames)");
    return exit_code;
}

// --frames N: the last frame saved as the screenshot.
int save_screenshot(const WindowOptions& options, glm::ivec2 size) {
    if (options.screenshot.empty()) return EXIT_SUCCESS;
    if (auto saved = io::save_image(options.screenshot, gl::read_display_framebuffer(0, size)); !saved)
        return failure(saved.error().message);
    std::cout << options.screenshot.string() << "\n";
    return EXIT_SUCCESS;
}

// `bench --window`'s report: what was measured, then a line per phase.
int bench_report(const bench::WindowBench& bench, const Window& w, glm::ivec2 size) {
    std::cout << "window bench: " << w.files.show_file().filename().string() << ", " << size.x << "x" << size.y << ", "
              << w.renderer_name << ", " << w.session.show().rig.fixtures.size() << " fixtures\n";
    for (const std::string& line : bench.report()) std::cout << line << "\n";
    return bench.failed() ? EXIT_FAILURE : EXIT_SUCCESS;
}

}  // namespace

int run_window(const WindowOptions& options) {
    auto show = open_window_show(options);
    if (!show) return failure(show.error().message);
    const std::string title = "previs - " + options.show.filename().string();
    auto context = gl::WindowContext::create(title);
    if (!context) return failure(context.error().message);
    gl::enable_debug_output();
    const auto start = std::chrono::steady_clock::now();
    auto opened = open_window(options, std::move(*show), start);
    if (!opened) return failure(opened.error().message);
    Window& w = **opened;

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // The layout persists in the user's config folder, never as imgui.ini beside their files.
    const std::optional<std::filesystem::path> ini = layout_file();
    const std::string ini_name = ini ? ini->string() : std::string();
    ImGui::GetIO().IniFilename = ini ? ini_name.c_str() : nullptr;
    ImGui::StyleColorsDark();
    if (const auto note = load_window_font(ImGui::GetIO())) std::cerr << "previs: " << *note << "\n";
    ImGui_ImplGlfw_InitForOpenGL((*context)->window(), false);
    install_input_callbacks((*context)->window(), w.input);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    std::unique_ptr<bench::WindowBench> bench;
    if (options.bench) {
        auto started = bench::WindowBench::start(title);
        if (!started) return failure(started.error().message);
        bench = std::move(*started);
    }

    int frame = 0, exit_code = EXIT_SUCCESS;
    auto last = start;
    while (!(*context)->should_close()) {
        glfwPollEvents();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        const InputFrame input = w.command_line.focusing > 0 ? w.input.unchanged() : w.input.next_frame();
        w.presses_seen += input.events - input.text.size();
        feed_imgui(input, ImGui::GetIO());
        ImGui::NewFrame();
        w.layout.new_frame();
        const auto now = std::chrono::steady_clock::now();
        const double time_s = std::chrono::duration<double>(now - start).count();
        const ImVec2 mouse_moved = ImGui::GetIO().MouseDelta;
        if (input.events > 0 || mouse_moved.x != 0.0f || mouse_moved.y != 0.0f) w.last_input = now;
        const Frame stepped = step_window(w, time_s, now);
        draw_panels(w, stepped, time_s, now);
        offer_recovery(w, now);
        if (ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed('Q', false))
            glfwSetWindowShouldClose((*context)->window(), GLFW_TRUE);
        ImGui::Render();
        const glm::ivec2 size = (*context)->framebuffer_size();
        // A screenshot's frames are all painted: the last is read back from the framebuffer.
        const bool painted = draw_view(w, stepped, size, now, !options.screenshot.empty());
        ++frame;
        const auto frame_us =
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - last);
        w.network.report_frame(static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(frame_us.count()));
        // A refused --command ends the window at once, so that a script learns of it.
        if (w.command_line.refused_queued > 0) break;
        if (options.frames > 0 && frame >= options.frames) {
            exit_code = save_screenshot(options, size);
            break;
        }
        if (painted) {
            (*context)->swap_buffers();
        } else {
            // Nothing new to show: wait for input, or for the next frame's time (60 a second).
            const double spent_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count();
            glfwWaitEventsTimeout(std::max(0.0, 1.0 / 60.0 - spent_s));
        }
        const auto end = std::chrono::steady_clock::now();
        const float ms = std::chrono::duration<float, std::milli>(end - last).count();
        last = end;
        for (int k = 0; k < w.panel.views; ++k) w.panes[std::size_t(k)].picture.frame_took(ms);
        if (bench) {
            const ViewRect view = split_view(w.layout.view(), w.panel.views).front();
            const ViewStatus& status = w.panes[0].picture.status();
            bench->frame(ms, status.scale, status.moving, status.drawn, w.presses_seen, view.origin + 0.5f * view.size);
            if (bench->done()) break;
        }
        w.panel.frame_ms = w.panel.frame_ms == 0.0f ? ms : 0.9f * w.panel.frame_ms + 0.1f * ms;
    }
    if (bench) exit_code = bench_report(*bench, w, (*context)->framebuffer_size());
    exit_code = close_window(w, exit_code);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return exit_code;
}

}  // namespace previs::app
