// previs: stage-lighting previsualisation. Parses the command line and hands over to a command.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "failure.hpp"
#include "previs/io/command_file.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/frame_size.hpp"
#include "option_checks.hpp"
#include "previs/core/atmosphere.hpp"
#include "previs/core/command_line.hpp"
#include "previs/core/exposure.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/text.hpp"

#if defined(__SANITIZE_ADDRESS__)
// Address-sanitizer builds: OpenImageIO's OpenVDB plugin, loaded when a JPEG or EXR is first saved,
// leaks a little at exit. Not ours; without this every `previs serve` test fails there.
extern "C" const char* __lsan_default_suppressions() { return "leak:libopenvdb\n"; }
#endif

namespace {

// CLI11 validator for --shard K/N.
CLI::Validator shard_check() {
    return CLI::Validator(
        [](std::string& text) {
            auto checked = previs::io::check_shard(text);
            return checked ? std::string() : checked.error().message;
        },
        "K/N");
}

// CLI11 validator for "WxH".
struct FrameSizeValidator : CLI::Validator {
    FrameSizeValidator() {
        name_ = "WxH";
        func_ = [](std::string& text) -> std::string {
            const auto size = previs::io::parse_frame_size(text);
            if (!size) return "expected WxH (each side 1 to 16384, e.g. 1280x720), got " + previs::in_quotes(text);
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

// --verbose, the same on every command that loads a show to draw it: every import loss of its
// types on stderr, not a line a type.
void add_verbose_option(CLI::App* app, bool& verbose) {
    app->add_flag("--verbose", verbose, "List every import loss of the show's fixture types, not a line a type");
}

// --look, the same on every headless command that renders: the display transform.
void add_look_option(CLI::App* app, previs::gl::DisplayLook& look) {
    app->add_option_function<std::string>(
           "--look", [&look](const std::string& name) { look = *previs::gl::parse_display_look(name); },
           "Display transform: standard (keeps a light's hue as it brightens) or aces (the per-channel ACES fit, "
           "for comparison)")
        ->check(CLI::IsMember({"standard", "aces"}));
}

// --samples, the same on every headless command that renders: anti-aliasing.
void add_samples_option(CLI::App* app, int& samples) {
    app->add_option("--samples", samples,
                    "Anti-aliasing: pictures of the same instant a part of a pixel apart, averaged in linear light")
        ->check(previs::app::whole_number_in(1, previs::gl::kMaxSamples));
}

// A subcommand added to the command line: what it runs once the line is parsed and it was chosen.
struct Command {
    CLI::App* app;
    std::function<int()> run;
};

// A command's options and its --size as given ("WxH", checked by FrameSizeValidator).
template <typename Options>
struct Sized {
    Options options;
    std::string size = "1280x720";
};

// Without a command: the window, its options on previs itself.
std::function<int()> add_window_options(CLI::App& cli) {
    using previs::app::whole_number_in;
    const auto window = std::make_shared<previs::app::WindowOptions>();
    cli.add_option("show", window->show, "Show file (JSON, or an MVR)")->check(CLI::ExistingFile);
    cli.add_option("--frames", window->frames, "Render this many frames, then exit")
        ->check(whole_number_in(1, 1000000));
    cli.add_option("--screenshot", window->screenshot, "With --frames: save the last frame here");
    cli.add_option("--select", window->select, "Fixtures selected at start, e.g. \"101-104, 201\"");
    cli.add_option("--cues", window->cues, "Cue file (default: the show's, or SHOW.cues.json beside it)");
    cli.add_option("--fixture-dir", window->fixture_dir,
                   "Folder of GDTF and QLC+ fixture files the Patch tab finds (default: $PREVIS_FIXTURE_DIR)")
        ->check(CLI::ExistingDirectory);
    cli.add_option(
           "--command", window->commands,
           "A command line to run at start, e.g. \"patch led_par 4\" or \"101 thru 104 at 50\" (again for more, in order)")
        ->check(CLI::Validator(
            [](std::string& line) {
                auto command = previs::parse_command(line);
                return command ? std::string() : command.error().message;
            },
            "COMMAND"));
    cli.add_option("--command-file", window->command_file,
                   "A file of command lines, one a line (# comments), run at start before the --command lines")
        ->check(CLI::ExistingFile);
    add_network_options(&cli, window->network);
    add_exposure_option(&cli, window->ev);
    return [window] {
        if (!window->screenshot.empty() && window->frames == 0) {
            std::cerr << "previs: --screenshot needs --frames N\n";
            return EXIT_FAILURE;
        }
        if (window->show.empty()) window->show = previs::app::demo_show();
        if (!window->command_file.empty()) {
            auto lines = previs::io::read_command_file(window->command_file);
            if (!lines) return previs::app::failure("--command-file: " + lines.error().message);
            window->commands.insert(window->commands.begin(), lines->begin(), lines->end());
        }
        return previs::app::run_window(*window);
    };
}

Command add_render_command(CLI::App& cli, const FrameSizeValidator& frame_size) {
    const auto render = std::make_shared<Sized<previs::app::RenderOptions>>();
    CLI::App* cmd = cli.add_subcommand("render", "Render one still of a show, headless");
    cmd->add_option("show", render->options.show, "Show file (JSON, or an MVR)")->required();
    cmd->add_option("--camera", render->options.camera, "Named camera (default: the show's first)");
    cmd->add_option("--size", render->size, "Image size")->check(frame_size);
    cmd->add_option("--view", render->options.view,
                    "What to show: the lit picture, a projection step, or haze: only the light the haze "
                    "scatters towards the camera, exposed as lit")
        ->check(CLI::IsMember({"lit", "uv", "gobo", "clip", "haze"}));
    cmd->add_option("--spot", render->options.spot,
                    "The fixture (by name) whose light the uv, gobo and clip views show");
    cmd->add_option("--out", render->options.out, "Output image: .png, .jpg or .exr")->required();
    add_exposure_option(cmd, render->options.ev);
    add_haze_option(cmd, render->options.haze);
    add_verbose_option(cmd, render->options.verbose);
    add_look_option(cmd, render->options.look);
    add_samples_option(cmd, render->options.samples);
    return {cmd, [render] {
                render->options.size = *previs::io::parse_frame_size(render->size);
                return previs::app::run_render(render->options);
            }};
}

Command add_bench_command(CLI::App& cli, const FrameSizeValidator& frame_size) {
    using namespace previs::app;
    const auto bench = std::make_shared<Sized<BenchOptions>>();
    BenchOptions& options = bench->options;
    CLI::App* cmd = cli.add_subcommand("bench", "Time headless frames (median and p95)");
    cmd->add_option("show", options.show, "Show file (default: the demo)");
    cmd->add_option("--size", bench->size, "Frame size")->check(frame_size);
    cmd->add_option("--frames", options.frames, "Frames to time")->check(whole_number_in(1, 100000));
    cmd->add_option("--fixtures", options.fixtures,
                    "Replace the rig by N generated fixtures lighting a constant total area")
        ->check(whole_number_in(1, int(previs::kMaxLights)));
    cmd->add_option("--cells", options.cells, "With --fixtures: each fixture a bar of C cells, C lights")
        ->check(whole_number_in(1, int(previs::kMaxLights)));
    cmd->add_flag("--overlap", options.overlap, "With --fixtures: aim them all at the stage centre");
    cmd->add_flag("!--no-shadows", options.shadows, "Render without shadow maps");
    cmd->add_flag("!--no-bodies", options.bodies, "Draw the light but not the fixtures themselves");
    cmd->add_flag("--network", options.network,
                  "Time the control network: write-to-snapshot latency, requests/s, frame cost");
    cmd->add_option("--clients", options.clients, "With --network: console clients")->check(whole_number_in(1, 16));
    cmd->add_option("--protocol", options.protocol,
                    "With --network: Modbus TCP, or Art-Net or sACN (64 universes from two sources)")
        ->check(CLI::IsMember({"modbus", "artnet", "sacn"}));

    const auto window = std::make_shared<bool>(false);
    cmd->add_flag(
        "--window", *window,
        "Drive the real window (an X display, e.g. xvfb-run -s \"-screen 0 1600x900x24\") through orbit, fade, "
        "typing and idle with xdotool: frame times, render scale and lost input per phase");
    cmd->add_flag("--stills", options.stills,
                  "Time cue stills (headless, shadows on, 1920x1080 unless --size): stills per second");
    cmd->add_flag(
        "--startup", options.startup,
        "Time a whole `previs render` (1920x1080 unless --size) phase by phase, against its still in-process");
    add_haze_option(cmd, options.haze);
    add_look_option(cmd, options.look);
    add_samples_option(cmd, options.samples);
    return {cmd, [bench, cmd, window] {
                BenchOptions& options = bench->options;
                // Stills are for review: measured at 1920x1080 unless asked otherwise.
                if ((options.stills || options.startup) && cmd->count("--size") == 0) bench->size = "1920x1080";
                options.size = *previs::io::parse_frame_size(bench->size);
                if (options.show.empty()) options.show = demo_show();
                if (*window) {
                    WindowOptions window_options;
                    window_options.show = options.show;
                    window_options.bench = true;
                    window_options.network.enabled = false;
                    return run_window(window_options);
                }
                if (cmd->count("--cells") > 0 && options.fixtures == 0)
                    return failure("bench: --cells needs --fixtures");
                if (std::size_t(options.fixtures) * std::size_t(options.cells) > previs::kMaxLights)
                    return failure("bench: --fixtures " + std::to_string(options.fixtures) + " --cells " +
                                   std::to_string(options.cells) + ": " +
                                   std::to_string(std::size_t(options.fixtures) * std::size_t(options.cells)) +
                                   " lights, more than the " + std::to_string(previs::kMaxLights) + " a show may have");
                if (options.network)
                    return options.protocol == "modbus" ? run_bench_network(options) : run_bench_dmx(options);
                if (options.startup) return run_bench_startup(options);
                return options.stills ? run_bench_stills(options) : run_bench(options);
            }};
}

Command add_replay_command(CLI::App& cli, const FrameSizeValidator& frame_size) {
    using namespace previs::app;
    const auto replay = std::make_shared<Sized<ReplayOptions>>();
    ReplayOptions& options = replay->options;
    CLI::App* cmd =
        cli.add_subcommand("replay",
                           "Play the cue list: in the window in real time, or headless (--out) as an image sequence");
    cmd->add_option("show", options.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    cmd->add_option("--cues", options.cues, "Cue file (default: the show's)")->check(CLI::ExistingFile);
    cmd->add_option("--out", options.out, "Headless: folder for frame-NNNNN.png (with --at: an image file)");
    cmd->add_option("--fps", options.fps, "Frames per second of the sequence")->check(number_in(1, 240));
    cmd->add_option("--from", options.from, "First cue (default: the first)");
    cmd->add_option("--to", options.to, "Last cue (default: the last)");
    cmd->add_option("--hold", options.hold_s, "Seconds each cue holds once complete")->check(number_in(0, 3600));
    cmd->add_option("--camera", options.camera, "Named camera (default: the show's first)");
    cmd->add_option("--size", replay->size, "Image size")->check(frame_size);
    cmd->add_option("--video", options.video, "Also encode the sequence to FILE.mp4 with ffmpeg");
    cmd->add_option("--at", options.at, "One image of the timeline at this time (s) into --out FILE")
        ->check(number_in(0, 1e6));
    cmd->add_flag("--instant", options.instant,
                  "Headless: heads jump where playback puts them instead of moving at their speeds");
    cmd->add_option("--frames", options.frames, "Headless: only frames A-B of the sequence (from 0), e.g. 0-99");
    cmd->add_option("--shard", options.shard,
                    "Headless: only the K-th of N contiguous chunks of the frames (K from 0), e.g. 0/4")
        ->check(shard_check());
    cmd->add_flag("--resume", options.resume, "Headless: skip the frames already in --out");
    cmd->add_option("--merge", options.merge,
                    "Encode the frames a sharded run wrote into DIR to --video (checking none is missing); "
                    "renders nothing");
    cmd->add_flag("--check", options.check, "Check every option and the plan, print it, render and write nothing");
    add_network_options(cmd, options.network);
    add_exposure_option(cmd, options.ev);
    add_haze_option(cmd, options.haze);
    add_verbose_option(cmd, options.verbose);
    add_look_option(cmd, options.look);
    add_samples_option(cmd, options.samples);
    return {cmd, [replay] {
                replay->options.size = *previs::io::parse_frame_size(replay->size);
                if (replay->options.show.empty()) replay->options.show = demo_show();
                return run_replay(replay->options);
            }};
}

Command add_stills_command(CLI::App& cli, const FrameSizeValidator& frame_size) {
    using namespace previs::app;
    const auto stills = std::make_shared<Sized<StillsOptions>>();
    StillsOptions& options = stills->options;
    CLI::App* cmd =
        cli.add_subcommand("stills", "Cue stills for review: an image per cue and camera, index.html, a contact sheet");
    cmd->add_option("show", options.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    cmd->add_option("--out", options.out, "Output folder")->required();
    cmd->add_option("--cues", options.cues, "Cue numbers, e.g. \"1, 2.5, 4-6\" (default: all)");
    cmd->add_option("--cue-file", options.cue_file, "Cue file (default: the show's)")->check(CLI::ExistingFile);
    cmd->add_option("--camera", options.cameras, "Camera (repeatable; default: every camera)")
        ->take_all()
        ->allow_extra_args(false);
    cmd->add_option("--shard", options.shard,
                    "Only the K-th of N contiguous chunks of the stills, cue by cue and camera by camera (K from 0), "
                    "e.g. 0/4; no index.html or contact sheet")
        ->check(shard_check());
    cmd->add_option("--at-phase", options.at_phase,
                    "The cues' effects at this phase, 0..1 of a period since each started (default 0: the moment "
                    "it starts)")
        ->check(number_in(0, 1));
    cmd->add_option("--size", stills->size, "Image size")->check(frame_size);
    add_exposure_option(cmd, options.ev);
    add_haze_option(cmd, options.haze);
    add_verbose_option(cmd, options.verbose);
    add_look_option(cmd, options.look);
    add_samples_option(cmd, options.samples);
    return {cmd, [stills] {
                stills->options.size = *previs::io::parse_frame_size(stills->size);
                if (stills->options.show.empty()) stills->options.show = demo_show();
                return run_stills(stills->options);
            }};
}

Command add_serve_command(CLI::App& cli, const FrameSizeValidator& frame_size) {
    using namespace previs::app;
    const auto serve = std::make_shared<Sized<ServeOptions>>();
    ServeOptions& options = serve->options;
    CLI::App* cmd = cli.add_subcommand("serve", "Headless: the stage follows the network (Modbus TCP, Art-Net, sACN)");
    cmd->add_option("show", options.show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    add_network_options(cmd, options.network);
    cmd->add_option("--snapshots", options.snapshots, "Where the SNAPSHOT coil writes snapshot-NNNN.png");
    cmd->add_option("--cues", options.cues, "The cue list the GO, BACK and RELEASE coils play (default: the show's)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--size", serve->size, "Frame size")->check(frame_size);
    cmd->add_option("--frames", options.frames, "Stop after this many frames")->check(whole_number_in(1, 1000000000));
    add_exposure_option(cmd, options.ev);
    add_verbose_option(cmd, options.verbose);
    return {cmd, [serve] {
                serve->options.size = *previs::io::parse_frame_size(serve->size);
                if (serve->options.show.empty()) serve->options.show = demo_show();
                return run_serve(serve->options);
            }};
}

Command add_export_mvr_command(CLI::App& cli) {
    using namespace previs::app;
    const auto export_mvr = std::make_shared<ExportMvrOptions>();
    CLI::App* cmd =
        cli.add_subcommand("export-mvr", "The show's rig and venue as an MVR, for CAD, consoles and other visualisers");
    cmd->add_option("show", export_mvr->show, "Show file (default: the demo)")->check(CLI::ExistingFile);
    cmd->add_option("--out", export_mvr->out, "The MVR file to write")->required();
    return {cmd, [export_mvr] {
                if (export_mvr->show.empty()) export_mvr->show = demo_show();
                return run_export_mvr(*export_mvr);
            }};
}

Command add_fixture_command(CLI::App& cli) {
    using namespace previs::app;
    const auto fixture = std::make_shared<FixtureOptions>();
    CLI::App* cmd = cli.add_subcommand(
        "fixture", "What previs makes of a fixture type file (.gdtf, .qxf or JSON): modes, channels, wheels, losses");
    cmd->add_option("file", fixture->file, "The fixture type file")->required();
    cmd->add_option("--mode", fixture->mode, "Only this DMX mode's channels (default: every mode's)");
    return {cmd, [fixture] { return run_fixture(*fixture); }};
}

Command add_console_command(CLI::App& cli) {
    using namespace previs::app;
    const auto console = std::make_shared<ConsoleOptions>();
    CLI::App* cmd =
        cli.add_subcommand("console", "A simulated lighting console: Modbus TCP writes, or Art-Net or sACN");
    cmd->add_option("--protocol", console->protocol, "What the console speaks")
        ->check(CLI::IsMember({"modbus", "artnet", "sacn"}));
    cmd->add_option("--connect", console->connect,
                    "Where to send, HOST:PORT (default: 127.0.0.1:1502 for Modbus, 127.0.0.1:6454 for "
                    "Art-Net, each universe's multicast group on loopback for sACN)");
    cmd->add_option("--priority", console->priority, "sACN: the packets' priority")->check(whole_number_in(0, 200));
    cmd->add_option("--source-name", console->source_name, "sACN: the source name previs shows");
    cmd->add_option("--set", console->set, "Slots to write, UNIVERSE.SLOT=VALUE[,...], e.g. 1.5=255");
    cmd->add_flag("--go", console->go, "Press GO");
    cmd->add_flag("--back", console->back, "Press BACK");
    cmd->add_flag("--snapshot", console->snapshot, "Press SNAPSHOT");
    cmd->add_option("--chase", console->chase, "Run a built-in chase at 44 Hz over the show's patch")
        ->check(CLI::IsMember({"figure8", "gobo", "color", "wave"}));
    cmd->add_option("--play", console->play, "Play a cue list console-side: fades computed here, DMX sent at 44 Hz")
        ->check(CLI::ExistingFile);
    cmd->add_option("--show", console->show, "The show whose patch the chase drives (default: the demo)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--fixtures", console->fixtures, "The chase's fixtures, e.g. \"101-104, 201\" (default: all)");
    cmd->add_option("--seconds", console->seconds, "Stop the chase after this long (default: until Ctrl-C)")
        ->check(number_in(0.01, 1e6));
    return {cmd, [console] {
                if (console->show.empty()) console->show = demo_show();
                return run_console(*console);
            }};
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App cli{
        "previs: stage-lighting previsualisation. Without a command, opens the window on "
        "SHOW (the demo show when none is given)."};
    cli.require_subcommand(0, 1);
    const FrameSizeValidator frame_size;

    bool gl_info = false;
    cli.add_flag("--gl-info", gl_info, "Print the OpenGL vendor, renderer and version, then exit");
    const std::function<int()> run_window = add_window_options(cli);
    const Command commands[] = {
        add_render_command(cli, frame_size),
        add_bench_command(cli, frame_size),
        add_replay_command(cli, frame_size),
        add_stills_command(cli, frame_size),
        add_serve_command(cli, frame_size),
        add_export_mvr_command(cli),
        add_fixture_command(cli),
        add_console_command(cli),
    };

    try {
        cli.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        // One line, as every other error; CLI11 quotes a refused value whole, which may be any length.
        std::cerr << "previs: " << previs::excerpt(previs::excerpt_words(e.what(), previs::kQuotedBytes), 480) << "\n";
        return EXIT_FAILURE;
    }

    if (gl_info) return previs::app::print_gl_info();
    for (const Command& command : commands)
        if (*command.app) return command.run();
    return run_window();
}
