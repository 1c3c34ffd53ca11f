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
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <span>
#include <vector>

#include "failure.hpp"
#include "command_line_panel.hpp"
#include "commands.hpp"
#include "cue_panel.hpp"
#include "dmx_input_panel.hpp"
#include "fixture_panel.hpp"
#include "orbit_camera.hpp"
#include "previs/control/frame_step.hpp"
#include "previs/control/network_state.hpp"
#include "show_panel.hpp"
#include "window_layout.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/render/renderer.hpp"
#include "previs/render/window_context.hpp"
#include "rig_view.hpp"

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
void handle_mouse(OrbitCamera& orbit, const Show& show, Stage& stage, Stage::Time now, FixturePanelState& fixtures,
                  RigEditor& rig, ExposureState& exposure, const ViewRect& view) {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse || !view.contains({io.MouseClickedPos[0].x, io.MouseClickedPos[0].y})) return;
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 9.0f) {
        // The meter reads the scene target, which is the view's size: pixels from its top left.
        const glm::vec2 in_view = glm::vec2(io.MousePos.x, io.MousePos.y) - view.origin;
        const glm::ivec2 pixel(in_view.x * io.DisplayFramebufferScale.x, in_view.y * io.DisplayFramebufferScale.y);
        if (meter_click(exposure, pixel, io.KeyAlt)) return;
        const glm::vec2 ndc = view.ndc({io.MousePos.x, io.MousePos.y});
        const Ray ray = camera_ray(orbit.camera(), view.size.x / view.size.y, ndc);
        if (rig_click(show, rig, fixtures, ray) || fixture_click(show, stage, now, fixtures, ray, io.KeyCtrl)) return;
    }
    const float height = view.size.y;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
        orbit.orbit(io.MouseDelta.x * 0.3f, io.MouseDelta.y * 0.3f);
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
    int debug_spot = 0;
    float frame_ms = 0.0f;  // smoothed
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
void network_section(const control::Server* server, const control::NetInput* input,
                     std::span<const Universe> universes, const Stage& stage, RequestRate& rate) {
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
        ImGui::TextWrapped("refused: address %llu, value %llu, function %llu, malformed %llu, not allowed %llu, "
                           "table full %llu, out of descriptors %llu",
                           count(stats.refused_address), count(stats.refused_value), count(stats.refused_function),
                           count(stats.malformed), count(stats.not_allowed), count(stats.full), count(stats.shed));
    else
        ImGui::TextUnformatted("refused: none");
    ImGui::TextWrapped("idle timeout %g s: %llu closed, %llu evicted",
                       std::chrono::duration<double>(server->idle_timeout()).count(), count(stats.idle_closed),
                       count(stats.evicted));
    if (stats.accept_backoffs > 0)
        ImGui::TextWrapped("out of file descriptors: the listener rested %llu times", count(stats.accept_backoffs));
    universe_ages(universes, stage);
}

void panel(const Show& show, PanelState& state, OrbitCamera& orbit, const std::string& renderer_name,
           const control::Server* server, const control::NetInput* input, std::span<const Universe> universes,
           const Stage& stage) {
    ImGui::Text("%.2f ms / frame (%.0f fps)", state.frame_ms, state.frame_ms > 0 ? 1000.0f / state.frame_ms : 0.0f);
    ImGui::TextDisabled("%s", renderer_name.c_str());
    section("Camera");
    for (const Camera& c : show.venue.cameras) {
        if (ImGui::Button(c.name.c_str())) orbit = OrbitCamera::from(c);
        ImGui::SameLine();
    }
    ImGui::NewLine();
    ImGui::SliderFloat("field of view", &orbit.fov_deg, 10.0f, 90.0f, "%.0f deg");
    section("View");
    for (gl::ViewMode mode :
         {gl::ViewMode::lit, gl::ViewMode::uv, gl::ViewMode::gobo, gl::ViewMode::clip, gl::ViewMode::haze}) {
        if (ImGui::RadioButton(std::string(gl::view_mode_name(mode)).c_str(), state.view == mode)) state.view = mode;
        ImGui::SameLine();
    }
    ImGui::NewLine();
    // The projection views pick among the spots the renderer gets: one per fixture, in rig order.
    // The haze view, as the lit one, shows them all.
    const std::size_t spot_count = show.rig.fixtures.size();
    const bool one_spot = state.view != gl::ViewMode::lit && state.view != gl::ViewMode::haze;
    if (one_spot && spot_count > 0) {
        const std::size_t i = std::min(std::size_t(state.debug_spot), spot_count - 1);
        ImGui::SliderInt("of fixture", &state.debug_spot, 0, int(spot_count) - 1,
                         show.rig.fixtures[i].name.c_str());
    }
    network_section(server, input, universes, stage, state.rate);
}


}  // namespace

std::filesystem::path cue_file_of(const Show& show, const std::filesystem::path& show_file,
                                  const std::filesystem::path& option) {
    if (!option.empty()) return option;
    if (!show.cues.empty()) return show.cues;
    return show_file.parent_path() / (show_file.stem().string() + ".cues.json");
}

int run_window(const WindowOptions& options) {
    if (!options.screenshot.empty())
        if (auto encoding = io::encoding_for(options.screenshot); !encoding) return failure(encoding.error().message);
    // What an MVR holds that previs does not take is said in the Show section.
    std::vector<std::string> notes;
    auto show = io::is_mvr_file(options.show) ? io::load_mvr_show(options.show, io::default_gobo_dir(), &notes)
                                              : io::load_show(options.show);
    if (!show) return failure(show.error().message);
    if (options.ev) show->exposure_ev100 = *options.ev;
    if (auto library = io::add_gobo_library(*show); !library) return failure(library.error().message);
    const auto server_options = network_server_options(options.network);
    if (!server_options) return failure(server_options.error().message);
    const auto input_options = network_input_options(options.network, show->dmx_input);
    if (!input_options) return failure(input_options.error().message);

    auto window = gl::WindowContext::create("previs - " + options.show.filename().string());
    if (!window) return failure(window.error().message);
    gl::enable_debug_output();
    auto renderer = gl::Renderer::create();
    if (!renderer) return failure(renderer.error().message);
    renderer->load(*show);
    const std::string renderer_name = gl::info().renderer;

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // The layout persists in the user's config folder, never as imgui.ini beside their files.
    const std::optional<std::filesystem::path> ini = layout_file();
    const std::string ini_name = ini ? ini->string() : std::string();
    ImGui::GetIO().IniFilename = ini ? ini_name.c_str() : nullptr;
    WindowLayout layout;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL((*window)->window(), true);
    ImGui_ImplOpenGL3_Init("#version 450 core");

    OrbitCamera orbit = OrbitCamera::from(show->venue.cameras.front());
    PanelState state;
    FixturePanelState fixtures;
    prepare_fixture_panel(fixtures, *show);
    if (!options.select.empty() && !select_fixtures(*show, fixtures, options.select))
        return failure("--select: expected fixture numbers such as \"101-104, 201\", got \"" + options.select + "\"");
    // The window serves the same protocol as `previs serve`; a port in use costs only the network.
    std::unique_ptr<control::Server> server;
    if (*server_options) {
        if (auto started = control::Server::start(**server_options); started) {
            server = std::move(*started);
            std::cout << "listening on " << server->address() << std::endl;
        } else {
            std::cerr << "previs: " << started.error().message << " (the window runs without the network)\n";
        }
    }
    std::unique_ptr<control::NetInput> input;
    if (*input_options) {
        if (auto started = control::NetInput::start(**input_options); started) {
            input = std::move(*started);
            std::cout << "listening for " << input->description() << std::endl;
        } else {
            std::cerr << "previs: " << started.error().message << " (the window runs without Art-Net and sACN)\n";
        }
    }
    CuePanelState cues;
    cues.file = cue_file_of(*show, options.show, options.cues);
    if (std::filesystem::exists(cues.file)) {
        auto list = io::load_cues(cues.file, show->rig);
        if (!list) return failure(list.error().message);
        cues.session = CueSession(std::move(*list));
    } else if (!options.cues.empty()) {
        return failure(options.cues.string() + ": no such file");
    }
    // The show's recovery is offered first (both are modals); the cue list's once it is settled.
    ShowPanelState show_panel_state = open_show_panel(options.show);
    for (const std::string& note : notes) show_panel_state.message += "; " + note;
    std::optional<std::filesystem::path> cue_recovery = io::newer_autosave(cues.file);
    std::vector<Universe> universes;
    control::FrameStep step(*show, stage_settings(options.network));
    RigEditor rig(*show, cues.session.list(), step.stage(), std::chrono::steady_clock::now());
    if (auto prepared = prepare_patch_panel(rig.patch, options.show, options.fixture_dir); !prepared) return failure(prepared.error().message);
    CommandLineState command_line;
    command_line.queued.assign(options.commands.begin(), options.commands.end());
    int frame = 0;
    auto last = std::chrono::steady_clock::now();
    const auto start = last;
    int exit_code = EXIT_SUCCESS;
    if (options.go) step.playback().go(0.0);
    while (!(*window)->should_close()) {
        glfwPollEvents();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        layout.new_frame();
        // Playback, spin, shake and strobe run on the window's clock. The coils drive the same
        // playback as the panel; SNAPSHOT has no meaning in the window. The panels below change
        // the programmer and playback after the step: the next frame shows what they did.
        const auto now = std::chrono::steady_clock::now();
        const double time_s = std::chrono::duration<double>(now - start).count();
        std::vector<control::Coil> presses;
        // Before anything reads the rig.
        if (auto imported = std::exchange(show_panel_state.imported, std::nullopt)) {
            put_imported(*show, std::move(*imported), rig, cues, step, fixtures, *renderer, now);
            show_panel_state.changes.changed(now);
        }
        if (edit_rig(*show, rig, cues, step, fixtures, *renderer, now)) show_panel_state.changes.changed(now);
        if (server) presses = server->take_presses();
        universes = control::latest_universes(server ? server->snapshot() : std::vector<Universe>{},
                                              input ? input->snapshot() : std::vector<Universe>{});
        const control::Frame stepped = step.step(*show, cues.session.list(),
                                                 {.presses = presses, .universes = universes, .time_s = time_s,
                                                  .now = now, .instant = fixtures.instant_moves});
        Stage& stage = step.stage();
        if (layout.begin(Dock::left, "previs")) {
            panel(*show, state, orbit, renderer_name, server.get(), input.get(), universes, stage);
            section("Show");
            show_panel(*show, show_panel_state, stepped.atmosphere, now);
            section("Command");
            command_line_section(command_line, {*show, rig, fixtures, show_panel_state, cues});
        }
        ImGui::End();
        if (layout.begin(Dock::right, "Rig")) {
            if (ImGui::BeginTabBar("rig")) {
                if (ImGui::BeginTabItem("Fixtures")) {
                    fixture_panel(*show, stage, now, fixtures);
                    ImGui::EndTabItem();
                }
                if (ImGui::BeginTabItem("Patch")) {
                    rig_panel(*show, rig, fixtures);
                    ImGui::EndTabItem();
                }
                ImGui::EndTabBar();
            }
        }
        ImGui::End();
        if (!show_panel_state.recovery && cue_recovery) cues.recovery = std::exchange(cue_recovery, std::nullopt);
        cue_panel(*show, stage, step.playback(), cues, stepped.playback, time_s, now, layout);
        const ViewRect view = layout.view();
        handle_mouse(orbit, *show, stage, now, fixtures, rig, show_panel_state.exposure, view);
        rig_overlay(*show, rig, fixtures, orbit.camera(), view);
        autosave(*show, cues, now);
        run_queued_command(command_line, {*show, rig, fixtures, show_panel_state, cues});
        // A recovered show replaces the one opened, with everything built on its rig; the cue
        // list (not edited yet: the prompt comes first) is read again against the recovered rig.
        std::optional<CueList> recovered_cues;
        auto recovered = show_recovery_prompt(show_panel_state, now, [&](const Show& candidate) -> Result<void> {
            if (!std::filesystem::exists(cues.file)) return {};
            auto list = io::load_cues(cues.file, candidate.rig);
            if (!list) return fail("the cue list does not fit the recovered rig: " + list.error().message);
            recovered_cues = std::move(*list);
            return {};
        });
        if (recovered) {
            *show = std::move(*recovered);
            renderer->load(*show);
            fixtures = {};
            prepare_fixture_panel(fixtures, *show);
            if (recovered_cues) cues.session = CueSession(std::move(*recovered_cues));
            cues.selected.reset();
            step = control::FrameStep(*show, stage_settings(options.network));
            rig.history = History<ShowDocument>(capture(*show, cues.session.list(), step.stage(), now));
            rig.loaded_gobos = show->gobos.size();
        }
        ImGui::Render();

        const glm::ivec2 size = (*window)->framebuffer_size();
        const PixelRect pixels =
            framebuffer_rect(view, {ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y}, size);
        if (pixels.size.x > 0 && pixels.size.y > 0) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glViewport(0, 0, size.x, size.y);
            glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            const gl::FrameSettings settings{.size = pixels.size, .origin = pixels.origin,
                                             .view = state.view, .debug_spot = std::size_t(state.debug_spot),
                                             .exposure_ev100 = frame_exposure(show_panel_state.exposure),
                                             .atmosphere = frame_air(show_panel_state.haze, stepped.atmosphere)};
            renderer->render(*show, stepped.spots, orbit.camera(), settings, 0);
            after_frame(show_panel_state.exposure, *renderer, *show, state.view == gl::ViewMode::lit,
                        std::min(ImGui::GetIO().DeltaTime, 0.1f));
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        }
        ++frame;
        if (server) {
            const auto frame_us = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - last);
            server->report_frame(static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(frame_us.count()));
        }
        if (options.frames > 0 && frame >= options.frames) {
            if (!options.screenshot.empty()) {
                if (auto saved = io::save_image(options.screenshot, gl::read_display_framebuffer(0, size)); !saved)
                    exit_code = failure(saved.error().message);
                else
                    std::cout << options.screenshot.string() << "\n";
            }
            break;
        }
        (*window)->swap_buffers();
        const auto end = std::chrono::steady_clock::now();
        const float ms = std::chrono::duration<float, std::milli>(end - last).count();
        last = end;
        state.frame_ms = state.frame_ms == 0.0f ? ms : 0.9f * state.frame_ms + 0.1f * ms;
    }

    // Unsaved changes survive the window too: the next start offers them for recovery.
    autosave(*show, cues, std::chrono::steady_clock::now(), true);
    close_show_panel(*show, show_panel_state);
    if (!command_line.queued.empty())
        exit_code = failure("the window closed before " + std::to_string(command_line.queued.size()) +
                            " --command lines ran (give more --frames)");
    if (command_line.refused_queued > 0) exit_code = EXIT_FAILURE;
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return exit_code;
}

}  // namespace previs::app
