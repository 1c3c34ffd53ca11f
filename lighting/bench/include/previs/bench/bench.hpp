// The benchmarks of `previs bench`: headless frame times, and the control network's latency and
// its cost to frames, with previs::control's own senders as the consoles. Each prints its report
// on stdout; an expected failure is returned (after the report, where the report shows it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "previs/core/result.hpp"
#include "previs/render/renderer.hpp"

namespace previs::bench {

struct BenchOptions {
    std::filesystem::path show;
    glm::ivec2 size{1280, 720};
    int frames = 100;
    int fixtures = 0;      // > 0: replace the show's rig with a generated one of this many
    int cells = 1;         // with fixtures: each a bar of this many cells (fixtures x cells lights)
    bool overlap = false;  // the generated rig all aimed at the stage centre
    bool shadows = true;
    bool bodies = true;               // draw the fixtures themselves
    bool network = false;             // --network: the control network's latency and its cost to frames
    int clients = 4;                  // with --network: console clients, each sending every universe at 44 Hz
    std::string protocol = "modbus";  // with --network: modbus, or artnet / sacn (64 universes, 2 sources)
    bool stills = false;        // --stills: cue stills per second (headless, shadows on, as `previs stills` makes them)
    bool startup = false;       // --startup: a whole `previs render` process phase by phase against its still
    std::optional<float> haze;  // --haze: the air's haze in percent, in all (as the headless commands draw it)
    gl::DisplayLook look = gl::DisplayLook::standard;  // --look: the display transform the frames use
    int samples = 1;  // --samples: anti-aliasing samples a frame or still (FrameSettings::samples)
};

// `previs bench [--fixtures N [--cells C]]`: the median and p95 frame time, then each pass's GPU time.
Result<void> run_frames(const BenchOptions& options);
// `--network`: console clients over Modbus TCP into the server while frames render.
Result<void> run_modbus(const BenchOptions& options);
// `--network --protocol artnet|sacn`: two sources of 64 universes into the network input.
Result<void> run_dmx(const BenchOptions& options);
// `--stills`: the show's cue stills rendered, read back and saved, serially and as `previs stills`
// does (encoding beside rendering), against a whole `previs render` process; then the PNG settings.
Result<void> run_stills(const BenchOptions& options);
// `--startup`: `previs render` processes (traced: startup_trace.hpp) phase by phase, then the whole
// process against the same still rendered and saved in-process, as a ratio (the goal: at most 2).
Result<void> run_startup(const BenchOptions& options);

}  // namespace previs::bench
