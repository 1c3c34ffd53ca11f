// `previs serve`: headless, the stage following the network. The Modbus server's and the Art-Net /
// sACN input's I/O threads own the sockets; this loop copies the universes once per frame, steps the stage as the window does (the
// GO, BACK and RELEASE coils drive the cue playback, the heads move at their types' speeds),
// renders, and answers the SNAPSHOT coil with a PNG of the look.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "headless.hpp"
#include "stop_signal.hpp"
#include "previs/control/frame_step.hpp"
#include "previs/control/network_state.hpp"
#include "previs/control/server.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/image_file.hpp"

namespace previs::app {

namespace {

std::filesystem::path snapshot_path(const std::filesystem::path& dir, int number) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot-%04d.png", number);
    return dir / name;
}

}  // namespace

Result<std::optional<control::ServerOptions>> network_server_options(const NetworkOptions& options) {
    if (!options.enabled) return std::nullopt;
    auto server_options =
        control::server_options(options.listen, options.allow, options.universes, options.idle_timeout_s);
    if (!server_options) return std::unexpected(server_options.error());
    return std::optional{std::move(*server_options)};
}

Result<std::optional<control::NetInputOptions>> network_input_options(const NetworkOptions& options,
                                                                      const DmxInput& show_input) {
    control::NetInputOptions input;
    input.interface = options.dmx_interface;
    const auto add_artnet = [&](const control::ArtNetPort& port) {
        if (std::ranges::find(input.map.artnet, port) == input.map.artnet.end()) input.map.artnet.push_back(port);
    };
    const auto add_sacn = [&](int u) {
        if (std::ranges::find(input.map.sacn, u) == input.map.sacn.end()) input.map.sacn.push_back(u);
    };
    for (const ArtNetRoute& r : show_input.artnet) add_artnet({{r.net, r.sub_net, r.universe}, r.previs_universe});
    for (const int u : show_input.sacn) add_sacn(u);
    for (const std::string& text : options.artnet) {
        auto port = control::parse_artnet_port(text);
        if (!port) return std::unexpected(port.error());
        add_artnet(*port);
    }
    for (const std::string& text : options.sacn) {
        auto universes = control::parse_sacn_universes(text);
        if (!universes) return std::unexpected(universes.error());
        for (const int u : *universes) add_sacn(u);
    }
    if (!options.enabled || (input.map.artnet.empty() && input.map.sacn.empty())) return std::nullopt;
    return std::optional{std::move(input)};
}

StageSettings stage_settings(const NetworkOptions& options) {
    return {.network_timeout = std::chrono::duration<double>(options.timeout_s),
            .on_silence = options.release_on_silence ? Silence::release : Silence::hold};
}

int run_serve(const ServeOptions& options) {
    const auto server_options = network_server_options(options.network);
    if (!server_options) return failure(server_options.error().message);
    if (!options.snapshots.empty() && !std::filesystem::is_directory(options.snapshots))
        return failure("--snapshots: " + options.snapshots.string() + ": not a directory");
    auto headless = open_headless(options.show, options.ev);
    if (!headless) return failure(headless.error().message);
    const Show& show = headless->show;
    if (show.venue.cameras.empty()) return failure(options.show.string() + ": the show has no camera");
    const auto input_options = network_input_options(options.network, show.dmx_input);
    if (!input_options) return failure(input_options.error().message);

    // Before the first "listening" line: whoever waits for it may interrupt at once.
    const StopOnSignal stop;
    // --no-network: the show's own look, rendered as the network would drive it.
    std::unique_ptr<control::Server> server;
    if (*server_options) {
        auto started = control::Server::start(**server_options);
        if (!started) return failure(started.error().message);
        server = std::move(*started);
        std::cout << "listening on " << server->address() << std::endl;
    } else {
        std::cout << "network off" << std::endl;
    }
    std::unique_ptr<control::NetInput> input;
    if (*input_options) {
        auto started = control::NetInput::start(**input_options);
        if (!started) return failure(started.error().message);
        input = std::move(*started);
        std::cout << "listening for " << input->description() << std::endl;
    }

    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size};
    // The coils GO, BACK and RELEASE drive the show's cue list, when it has one.
    CueList cues;
    if (const auto file = cue_file_of(show, options.show, options.cues); std::filesystem::exists(file)) {
        auto list = io::load_cues(file, show.rig);
        if (!list) return failure(list.error().message);
        cues = std::move(*list);
    }
    control::FrameStep step(show, stage_settings(options.network));
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::microseconds(1'000'000 / kDmxRefreshHz);
    const auto start = Clock::now();
    auto next = start;
    std::uint32_t frames = 0;
    int snapshots = 0;
    while (!stop.requested() && (options.frames == 0 || static_cast<int>(frames) < options.frames)) {
        const auto frame_start = Clock::now();
        // Presses first, then the universes: a snapshot shows every write sent before its press.
        const std::vector<control::Coil> presses = server ? server->take_presses() : std::vector<control::Coil>{};
        const std::vector<Universe> universes =
            control::latest_universes(server ? server->snapshot() : std::vector<Universe>{},
                                      input ? input->snapshot() : std::vector<Universe>{});
        const double t = std::chrono::duration<double>(frame_start - start).count();
        const control::Frame frame =
            step.step(show, cues, {.presses = presses, .universes = universes, .time_s = t, .now = frame_start});
        settings.atmosphere = frame.atmosphere;  // the hazers follow the network as every fixture does
        headless->renderer.render(show, frame.spots, show.venue.cameras[0], settings, target.framebuffer());
        const PlaybackState& output = frame.playback;
        for (const control::Coil coil : presses) {
            if (coil != control::Coil::snapshot) {
                std::cout << control::coil_name(coil);
                if (output.current) std::cout << ": cue " << cues.cues[*output.current].number.text();
                if (cues.cues.empty()) std::cout << " (the show has no cue list)";
                std::cout << std::endl;
                continue;
            }
            if (options.snapshots.empty()) {
                std::cout << "snapshot pressed, but no --snapshots DIR given" << std::endl;
                continue;
            }
            const auto file = snapshot_path(options.snapshots, snapshots + 1);
            if (auto saved = io::save_image(file, target.read_display()); !saved) {
                std::cerr << "previs: " << saved.error().message << "\n";
                continue;
            }
            server->report_snapshot(static_cast<std::uint32_t>(++snapshots));
            std::cout << file.string() << std::endl;
        }
        ++frames;
        const auto frame_us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - frame_start);
        if (server) server->report_frame(frames, static_cast<std::uint32_t>(frame_us.count()));
        next += period;
        if (next < Clock::now()) next = Clock::now();  // a slow frame: do not try to catch up
        std::this_thread::sleep_until(next);
    }
    return EXIT_SUCCESS;
}

}  // namespace previs::app
