// previs: stage-lighting previsualisation. Parses the command line and hands over to a command.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "previs/io/frame_size.hpp"
#include "option_checks.hpp"
#include "previs/core/atmosphere.hpp"
#include "previs/core/command_line.hpp"
#include "previs/core/exposure.hpp"

#if defined(__SANITIZE_ADDRESS__)
// Address-sanitizer builds: OpenImageIO's OpenVDB plugin, loaded when an image is first saved,
// leaks a little at exit. Not ours; without this every `previs serve` test fails there.
extern "C" const char* __lsan_default_suppressions() { return "leak:libopenvdb\n"; }
#endif

namespace {

// CLI11 validator for "WxH".
struct FrameSizeValidator : CLI::Validator {
    FrameSizeValidator() {
        name_ = "WxH";
        func_ = [](std::string& text) -> std::string {
            const auto size = previs::io::parse_frame_size(text);
            if (!size) return "expected WxH (each side 1 to 16384, e.g. 1280x720), got \"" + text + "\"";
            return previs::io::frame_size_problem(*size, previs::io::available_memory_bytes());
        };
    }
};

// The network's options (Modbus TCP, Art-Net, sACN), the same on `previs serve` and the window.
void add_network_options(CLI::App* app, previs::app::NetworkOptions& network) {
    using previs::app::number_in, previs::app::whole_number_in;
    app->add_option("--listen", network.listen,
                    "Modbus TCP address, HOST:PORT (port 0: any free); beyond loopback only when given");
    app->add_option("--universes", network.universes, "DMX universes served")->check(whole_number_in(1, 128));
    app->add_option("--allow", network.allow, "Only peers in this IPv4 network, A.B.C.D/N (repeatable)")
        ->take_all()
        ->allow_extra_args(false);
    app->add_flag("!--no-network", network.enabled, "No Modbus TCP server, no Art-Net, no sACN");
    app->add_option("--artnet", network.artnet,
                    "Art-Net port-address NET:SUB:UNI drives previs universe U: NET:SUB:UNI=U (repeatable)")
        ->take_all()
        ->allow_extra_args(false);
    app->add_option("--sacn", network.sacn, "sACN (E1.31) universes U or U-V, the same previs universes (repeatable)")
        ->take_all()
        ->allow_extra_args(false);
    app->add_option("--dmx-interface", network.dmx_interface,
                    "Art-Net and sACN: the IPv4 address of the interface listened on (default loopback)");
    app->add_option("--network-timeout", network.timeout_s, "Seconds after which a universe's silence counts")
        ->check(number_in(0.1, 3600));
    app->add_option("--idle-timeout", network.idle_timeout_s,
                    "Seconds after which a peer that sends no request is closed")
        ->check(number_in(1, 3600));
    app->add_option("--on-silence", network.release_on_silence,
                    "What a silent universe's values do: hold (stay on stage) or release")
        ->transform(CLI::CheckedTransformer(std::map<std::string, bool>{{"hold", false}, {"release", true}}));
}

// --ev, the same on every command that renders: the exposure instead of the show's.
void add_exposure_option(CLI::App* app, std::optional<float>& ev) {
    app->add_option("--ev", ev, "Exposure, EV at ISO 100 (higher is darker), instead of the show's exposure_ev100")
        ->check(previs::app::number_in(previs::kMinEv100, previs::kMaxEv100));
}

// --haze, the same on every headless command that draws frames: the haze in all (drawn_atmosphere).
void add_haze_option(CLI::App* app, std::optional<float>& haze) {
    app->add_option("--haze", haze,
                    "Haze in percent (0 to 100) the frames are drawn in, instead of the show's and its hazers'")
        ->check(previs::app::number_in(0, previs::kMaxHazePercent));
}

}  // namespace

int main(int argc, char** argv) {
    using namespace previs::app;
    CLI::App cli{"previs: stage-lighting previsualisation. Without a command, opens the window on "
                 "SHOW (the demo show when none is given)."};
    cli.require_subcommand(0, 1);
    const FrameSizeValidator frame_size;

    bool gl_info = false;
    cli.add_flag("--gl-info", gl_info, "Print the OpenGL vendor, renderer and version, then exit");
    WindowOptions window;
    cli.add_option("show", window.show, "Show file (JSON, or an MVR)")->check(CLI::ExistingFile);
    cli.add_option("--frames", window.frames, "Render this many frames, then exit")->check(whole_number_in(1, 1000000));
    cli.add_option("--screenshot", window.screenshot, "With --frames: save the last frame here");
    cli.add_option("--select", window.select, "Fixtures selected at start, e.g. \"101-104, 201\"");
    cli.add_option("--cues", window.cues, "Cue file (default: the show's, or SHOW.cues.json beside it)");
    cli.add_option("--fixture-dir", window.fixture_dir,
                   "Folder of GDTF and QLC+ fixture files the Patch tab finds (default: $PREVIS_FIXTURE_DIR)")
        ->check(CLI::ExistingDirectory);
    cli.add_option("--command", window.commands,
                   "A command line to run at start, e.g. \"patch led_par 4\" (again for more, in order)")
        ->check(CLI::Validator(
            [](std::string& line) {
                auto command = previs::parse_command(line);
                return command ? std::string() : command.error().message;
            },
            "COMMAND"));
    add_network_options(&cli, window.network);
    add_exposure_option(&cli, window.ev);

    RenderOptions render;
    std::string render_size = "1280x720";
    CLI::App* render_cmd = cli.add_subcommand("render", "Render one still of a show, headless");
    render_cmd->add_option("show", render.show, "Show file (JSON, or an MVR)")->required();
    render_cmd->add_option("--camera", render.camera, "Named camera (default: the show's first)");
    render_cmd->add_option("--size", render_size, "Image size")->check(frame_size);
    render_cmd->add_option("--view", render.view,
                           "What to show: the lit picture, a projection step, or haze: only the light the haze "
                           "scatters towards the camera, exposed as lit")
        ->check(CLI::IsMember({"lit", "uv", "gobo", "clip", "haze"}));
    render_cmd->add_option("--spot", render.spot, "The fixture (by name) whose light the uv, gobo and clip views show");
    render_cmd->add_option("--out", render.out, "Output image: .png, .jpg or .exr")->required();
    add_exposure_option(render_cmd, render.ev);
    add_haze_option(render_cmd, render.haze);

    BenchOptions bench;
    std::string bench_size = "1280x720";
    CLI::App* bench_cmd = cli.add_subcommand("bench", "Time headless frames (median and p95)");
    bench_cmd->add_option("show", bench.show, "Show file (default: the demo)");
    bench_cmd->add_option("--size", bench_size, "Frame size")->check(frame_size);
    bench_cmd->add_option("--frames", bench.frames, "Frames to time")->check(whole_number_in(1, 100000));
    bench_cmd->add_option("--fixtures", bench.fixtures,
                          "Replace the rig by N generated fixtures lighting a constant total area")
        ->check(whole_number_in(1, 1024));
    bench_cmd->add_flag("--overlap", bench.overlap, "With --fixtures: aim them all at the stage centre");
    bench_cmd->add_flag("!--no-shadows", bench.shadows, "Render without shadow maps");
    bench_cmd->add_flag("!--no-bodies", bench.bodies, "Draw the light but not the fixtures themselves");
    bench_cmd->add_flag("--network", bench.network,
                        "Time the control network: write-to-snapshot latency, requests/s, frame cost");
    bench_cmd->add_option("--clients", bench.clients, "With --network: console clients")->check(whole_number_in(1, 16));
    bench_cmd->add_option("--protocol", bench.protocol,
                          "With --network: Modbus TCP, or Art-Net or sACN (64 universes from two sources)")
        ->check(CLI::IsMember({"modbus", "artnet", "sacn"}));

    bench_cmd->add_flag("--stills", bench.stills,
                        "Time cue stills (headless, shadows on, 1920x1080 unless --size): stills per second");
    add_haze_option(bench_cmd, bench.haze);

    ReplayOptions replay;
    std::string replay_size = "1280x720";
    CLI::App* replay_cmd = cli.add_subcommand(
        "replay", "Play the cue list: in the window in real time, or headless (--out) as an image sequence");
    replay_cmd->add_option("show", replay.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    replay_cmd->add_option("--cues", replay.cues, "Cue file (default: the show's)")->check(CLI::ExistingFile);
    replay_cmd->add_option("--out", replay.out, "Headless: folder for frame-NNNNN.png (with --at: an image file)");
    replay_cmd->add_option("--fps", replay.fps, "Frames per second of the sequence")->check(number_in(1, 240));
    replay_cmd->add_option("--from", replay.from, "First cue (default: the first)");
    replay_cmd->add_option("--to", replay.to, "Last cue (default: the last)");
    replay_cmd->add_option("--hold", replay.hold_s, "Seconds each cue holds once complete")->check(number_in(0, 3600));
    replay_cmd->add_option("--camera", replay.camera, "Named camera (default: the show's first)");
    replay_cmd->add_option("--size", replay_size, "Image size")->check(frame_size);
    replay_cmd->add_option("--video", replay.video, "Also encode the sequence to FILE.mp4 with ffmpeg");
    replay_cmd->add_option("--at", replay.at, "One image of the timeline at this time (s) into --out FILE")
        ->check(number_in(0, 1e6));
    replay_cmd->add_flag("--instant", replay.instant,
                         "Headless: heads jump where playback puts them instead of moving at their speeds");
    add_network_options(replay_cmd, replay.network);
    add_exposure_option(replay_cmd, replay.ev);
    add_haze_option(replay_cmd, replay.haze);

    StillsOptions stills;
    std::string stills_size = "1280x720";
    CLI::App* stills_cmd =
        cli.add_subcommand("stills", "Cue stills for review: an image per cue and camera, index.html, a contact sheet");
    stills_cmd->add_option("show", stills.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    stills_cmd->add_option("--out", stills.out, "Output folder")->required();
    stills_cmd->add_option("--cues", stills.cues, "Cue numbers, e.g. \"1, 2.5, 4-6\" (default: all)");
    stills_cmd->add_option("--cue-file", stills.cue_file, "Cue file (default: the show's)")->check(CLI::ExistingFile);
    stills_cmd->add_option("--camera", stills.cameras, "Camera (repeatable; default: every camera)")
        ->take_all()
        ->allow_extra_args(false);
    stills_cmd->add_option("--size", stills_size, "Image size")->check(frame_size);
    add_exposure_option(stills_cmd, stills.ev);
    add_haze_option(stills_cmd, stills.haze);

    ServeOptions serve;
    std::string serve_size = "1280x720";
    CLI::App* serve_cmd = cli.add_subcommand("serve", "Headless: the stage follows the network (Modbus TCP, Art-Net, sACN)");
    serve_cmd->add_option("show", serve.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    add_network_options(serve_cmd, serve.network);
    serve_cmd->add_option("--snapshots", serve.snapshots, "Where the SNAPSHOT coil writes snapshot-NNNN.png");
    serve_cmd->add_option("--cues", serve.cues, "The cue list the GO, BACK and RELEASE coils play (default: the show's)")
        ->check(CLI::ExistingFile);
    serve_cmd->add_option("--size", serve_size, "Frame size")->check(frame_size);
    serve_cmd->add_option("--frames", serve.frames, "Stop after this many frames")->check(whole_number_in(1, 1000000000));
    add_exposure_option(serve_cmd, serve.ev);

    ExportMvrOptions export_mvr;
    CLI::App* export_cmd =
        cli.add_subcommand("export-mvr", "The show's rig and venue as an MVR, for CAD, consoles and other visualisers");
    export_cmd->add_option("show", export_mvr.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    export_cmd->add_option("--out", export_mvr.out, "The MVR file to write")->required();

    ConsoleOptions console;
    CLI::App* console_cmd =
        cli.add_subcommand("console", "A simulated lighting console: Modbus TCP writes, or Art-Net or sACN");
    console_cmd->add_option("--protocol", console.protocol, "What the console speaks")
        ->check(CLI::IsMember({"modbus", "artnet", "sacn"}));
    console_cmd->add_option("--connect", console.connect,
                            "Where to send, HOST:PORT (default: 127.0.0.1:1502 for Modbus, 127.0.0.1:6454 for "
                            "Art-Net, each universe's multicast group on loopback for sACN)");
    console_cmd->add_option("--priority", console.priority, "sACN: the packets' priority")->check(whole_number_in(0, 200));
    console_cmd->add_option("--source-name", console.source_name, "sACN: the source name previs shows");
    console_cmd->add_option("--set", console.set, "Slots to write, UNIVERSE.SLOT=VALUE[,...], e.g. 1.5=255");
    console_cmd->add_flag("--go", console.go, "Press GO");
    console_cmd->add_flag("--back", console.back, "Press BACK");
    console_cmd->add_flag("--snapshot", console.snapshot, "Press SNAPSHOT");
    console_cmd->add_option("--chase", console.chase, "Run a built-in chase at 44 Hz over the show's patch")
        ->check(CLI::IsMember({"figure8", "gobo", "color", "wave"}));
    console_cmd->add_option("--play", console.play,
                            "Play a cue list console-side: fades computed here, DMX sent at 44 Hz")
        ->check(CLI::ExistingFile);
    console_cmd->add_option("--show", console.show, "The show whose patch the chase drives (default: the demo)")
        ->check(CLI::ExistingFile);
    console_cmd->add_option("--fixtures", console.fixtures, "The chase's fixtures, e.g. \"101-104, 201\" (default: all)");
    console_cmd->add_option("--seconds", console.seconds, "Stop the chase after this long (default: until Ctrl-C)")
        ->check(number_in(0.01, 1e6));

    try {
        cli.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "previs: " << e.what() << "\n";  // one line, as every other error
        return EXIT_FAILURE;
    }

    if (gl_info) return print_gl_info();
    if (*render_cmd) {
        render.size = *previs::io::parse_frame_size(render_size);
        return run_render(render);
    }
    if (*bench_cmd) {
        // Stills are for review: measured at 1920x1080 unless asked otherwise.
        if (bench.stills && bench_cmd->count("--size") == 0) bench_size = "1920x1080";
        bench.size = *previs::io::parse_frame_size(bench_size);
        if (bench.show.empty()) bench.show = demo_show();
        if (bench.network) return bench.protocol == "modbus" ? run_bench_network(bench) : run_bench_dmx(bench);
        return bench.stills ? run_bench_stills(bench) : run_bench(bench);
    }
    if (*replay_cmd) {
        replay.size = *previs::io::parse_frame_size(replay_size);
        if (replay.show.empty()) replay.show = demo_show();
        return run_replay(replay);
    }
    if (*stills_cmd) {
        stills.size = *previs::io::parse_frame_size(stills_size);
        if (stills.show.empty()) stills.show = demo_show();
        return run_stills(stills);
    }
    if (*serve_cmd) {
        serve.size = *previs::io::parse_frame_size(serve_size);
        if (serve.show.empty()) serve.show = demo_show();
        return run_serve(serve);
    }
    if (*export_cmd) {
        if (export_mvr.show.empty()) export_mvr.show = demo_show();
        return run_export_mvr(export_mvr);
    }
    if (*console_cmd) {
        if (console.show.empty()) console.show = demo_show();
        return run_console(console);
    }
    if (!window.screenshot.empty() && window.frames == 0) {
        std::cerr << "previs: --screenshot needs --frames N\n";
        return EXIT_FAILURE;
    }
    if (window.show.empty()) window.show = demo_show();
    return run_window(window);
}
