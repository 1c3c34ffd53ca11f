// The `previs` subcommands, each a function from parsed options to an exit code. Errors are
// printed by them as one line on stderr.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "previs/bench/bench.hpp"
#include "previs/control/network.hpp"
#include "previs/core/show.hpp"
#include "previs/io/replay_plan.hpp"
#include "previs/io/stills_plan.hpp"
#include "previs/render/renderer.hpp"

namespace previs::app {

std::filesystem::path demo_show();

struct RenderOptions {
    std::filesystem::path show;
    std::string camera;  // empty: the show's first
    glm::ivec2 size{1280, 720};
    std::string view = "lit";
    std::string spot;  // a fixture's name, for the uv, gobo and clip views; empty: the first
    std::filesystem::path out;
    std::optional<float> ev;                           // --ev: the exposure (EV100) instead of the show's
    std::optional<float> haze;                         // --haze: the air's haze in percent, in all (drawn_atmosphere)
    gl::DisplayLook look = gl::DisplayLook::standard;  // --look: the display transform
    int samples = 1;       // --samples: anti-aliasing samples a picture (FrameSettings::samples)
    bool verbose = false;  // --verbose: every import loss of the show's types, not a line a type
};
int run_render(const RenderOptions& options);

using bench::BenchOptions;
int run_bench(const BenchOptions& options);
int run_bench_network(const BenchOptions& options);
int run_bench_dmx(const BenchOptions& options);
int run_bench_stills(const BenchOptions& options);
int run_bench_startup(const BenchOptions& options);
int run_bench_antialiasing(const BenchOptions& options);

using control::NetworkOptions;

struct WindowOptions {
    std::filesystem::path show;
    int frames = 0;  // > 0: render this many frames, then exit
    std::filesystem::path screenshot;
    std::string select;  // fixture numbers selected at start, "101-104, 201"
    NetworkOptions network;
    std::filesystem::path cues;          // the cue list; empty: the show's own (see io::cue_file_of)
    bool go = false;                     // GO at start (`previs replay`)
    std::optional<float> ev;             // --ev: the show's exposure replaced (EV100)
    std::vector<std::string> commands;   // command lines (command_line.hpp) run at start, in order
    std::filesystem::path command_file;  // --command-file: more of them, run first (io/command_file.hpp)
    std::filesystem::path fixture_dir;   // --fixture-dir: GDTF and QLC+ files for the Patch tab's search
    bool bench = false;                  // `bench --window`: driven through window_bench's script, then its report
};
int run_window(const WindowOptions& options);

// `previs replay`: without --out the window plays the list in real time; with --out, headless,
// the timeline (replay_timeline) as an image sequence, frame k at t = k / fps: the request
// io::plan_replay checks, and how its frames are drawn.
struct ReplayOptions : io::ReplayRequest {
    glm::ivec2 size{1280, 720};
    NetworkOptions network;                            // the window's server
    std::optional<float> haze;                         // --haze, headless: the air's haze in percent, in all
    gl::DisplayLook look = gl::DisplayLook::standard;  // --look, headless: the display transform
    int samples = 1;       // --samples, headless: anti-aliasing samples a frame (FrameSettings::samples)
    bool instant = false;  // --instant, headless: heads jump where playback puts them (no slew)
    bool check = false;    // --check: check everything and render nothing
    bool verbose = false;  // --verbose: every import loss of the show's types
};
int run_replay(const ReplayOptions& options);

// `previs stills`: one image per cue and camera at the cue's end state, index.html and a
// contact sheet; deterministic: the request io::plan_stills checks, and how the stills are drawn.
struct StillsOptions : io::StillsRequest {
    std::optional<float> haze;                         // --haze: the air's haze in percent, in all
    gl::DisplayLook look = gl::DisplayLook::standard;  // --look: the display transform
    int samples = 1;        // --samples: anti-aliasing samples a picture (FrameSettings::samples)
    bool verbose = false;   // --verbose: every import loss of the show's types
    double at_phase = 0.0;  // --at-phase: the cues' effects at this phase (0..1 of a period)
};
int run_stills(const StillsOptions& options);

struct ServeOptions {
    std::filesystem::path show;
    NetworkOptions network;
    std::filesystem::path snapshots;  // where the SNAPSHOT coil writes snapshot-NNNN.png
    std::filesystem::path cues;       // the list GO, BACK and RELEASE play; empty: the show's own
    glm::ivec2 size{1280, 720};
    int frames = 0;           // > 0: stop after this many frames
    std::optional<float> ev;  // --ev: the exposure (EV100) instead of the show's
    bool verbose = false;     // --verbose: every import loss of the show's types
};
int run_serve(const ServeOptions& options);

struct ConsoleOptions {
    std::string protocol = "modbus";             // modbus, artnet, sacn
    std::string connect;                         // HOST:PORT; empty: the protocol's default (see main.cpp)
    int priority = 100;                          // sACN
    std::string source_name = "previs console";  // sACN
    std::string set;                             // "U.S=V[,U.S=V...]"
    bool go = false, back = false, snapshot = false;
    std::filesystem::path show;  // the patch the chase drives; empty: the demo
    std::string chase;           // a built-in chase: figure8, gobo, color, wave
    std::filesystem::path play;  // a cue list played console-side (fades here, DMX at 44 Hz)
    std::string fixtures;        // the chase's fixtures, "101-104, 201"; empty: the whole rig
    double seconds = 0;          // > 0: stop the chase after this long; 0: until Ctrl-C
};
int run_console(const ConsoleOptions& options);

// `previs export-mvr`: the show's rig and venue as an MVR (io::save_mvr).
struct ExportMvrOptions {
    std::filesystem::path show;
    std::filesystem::path out;  // FILE.mvr
};
int run_export_mvr(const ExportMvrOptions& options);

// `previs fixture FILE [--mode NAME]`: what previs makes of a fixture type file (describe_type).
struct FixtureOptions {
    std::filesystem::path file;       // .gdtf, .qxf or a previs type (JSON)
    std::optional<std::string> mode;  // only this mode's channels; none: every mode's
};
int run_fixture(const FixtureOptions& options);

// What the show's imported types lost, once on stderr: a line a type, or every loss when
// `verbose` (--verbose of render, stills, replay and serve; import_loss_report).
void print_import_losses(const Show& show, bool verbose);

int print_gl_info();

}  // namespace previs::app
