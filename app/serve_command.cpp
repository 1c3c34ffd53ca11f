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
#include "previs/control/network.hpp"
#include "previs/core/show_session.hpp"
#include "previs/io/session_files.hpp"
#include "previs/io/image_file.hpp"

namespace previs::app {

namespace {

std::filesystem::path snapshot_path(const std::filesystem::path& dir, int number) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot-%04d.png", number);
    return dir / name;
}

// A SNAPSHOT press: the frame just rendered as DIR/snapshot-NNNN.png, its number in the status.
void save_snapshot(const std::filesystem::path& dir, const gl::OffscreenTarget& target, control::Network& network,
                   int& snapshots) {
    if (dir.empty()) {
        std::cout << "snapshot pressed, but no --snapshots DIR given" << std::endl;
        return;
    }
    const auto file = snapshot_path(dir, snapshots + 1);
    if (auto saved = io::save_image(file, target.read_display()); !saved) {
        std::cerr << "previs: " << saved.error().message << "\n";
        return;
    }
    network.server()->report_snapshot(static_cast<std::uint32_t>(++snapshots));
    std::cout << file.string() << std::endl;
}

// A playback press, with the cue it left on stage.
void say_press(control::Coil coil, const CueList& cues, const PlaybackState& output) {
    std::cout << control::coil_name(coil);
    if (output.current) std::cout << ": cue " << cues.cues[*output.current].number.text();
    if (cues.cues.empty()) std::cout << " (the show has no cue list)";
    std::cout << std::endl;
}

}  // namespace

int run_serve(const ServeOptions& options) {
    if (const auto checked = control::network_server_options(options.network); !checked)
        return failure(checked.error().message);
    if (!options.snapshots.empty() && !std::filesystem::is_directory(options.snapshots))
        return failure("--snapshots: " + options.snapshots.string() + ": not a directory");
    // The coils GO, BACK and RELEASE drive the show's cue list, when it has one.
    auto opened = io::open_show(options.show, options.cues, false);
    if (!opened) return failure(opened.error().message);
    if (options.ev) opened->show.exposure_ev100 = *options.ev;
    if (opened->show.camera_count() == 0) return failure(options.show.string() + ": the show has no camera");
    print_import_losses(opened->show, options.verbose);
    auto headless = start_renderer(opened->show);
    if (!headless) return failure(headless.error().message);
    // Before the first "listening" line: whoever waits for it may interrupt at once.
    const StopOnSignal stop;
    // --no-network: the show's own look, rendered as the network would drive it.
    auto network =
        control::Network::start(options.network, opened->show.dmx_input, control::Network::Start::all_or_nothing);
    if (!network) return failure(network.error().message);
    for (const std::string& line : network->started()) std::cout << line << std::endl;

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    ShowSession session(std::move(opened->show), std::move(opened->cues), control::stage_settings(options.network),
                        start);
    gl::OffscreenTarget target(options.size);
    const auto period = std::chrono::microseconds(1'000'000 / kDmxRefreshHz);
    auto next = start;
    std::uint32_t frames = 0;
    int snapshots = 0;
    while (!stop.requested() && (options.frames == 0 || static_cast<int>(frames) < options.frames)) {
        const auto frame_start = Clock::now();
        const control::NetworkFrame in = network->poll();
        const double t = std::chrono::duration<double>(frame_start - start).count();
        const Frame frame =
            session.frame({.presses = in.presses, .universes = in.universes, .time_s = t, .now = frame_start});
        // The hazers follow the network as every fixture does.
        const gl::FrameSettings settings{.size = options.size, .atmosphere = frame.atmosphere};
        const Show& show = session.show();
        if (auto drawn = headless->renderer.render(show, frame.spots, show.camera(0), settings, target.framebuffer());
            !drawn)
            return failure(drawn.error().message);
        for (const control::Coil coil : in.coils) {
            if (coil == control::Coil::snapshot) save_snapshot(options.snapshots, target, *network, snapshots);
            else say_press(coil, session.cues().list(), frame.playback);
        }
        ++frames;
        const auto frame_us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - frame_start);
        network->report_frame(frames, static_cast<std::uint32_t>(frame_us.count()));
        next += period;
        if (next < Clock::now()) next = Clock::now();  // a slow frame: do not try to catch up
        std::this_thread::sleep_until(next);
    }
    return EXIT_SUCCESS;
}

}  // namespace previs::app
