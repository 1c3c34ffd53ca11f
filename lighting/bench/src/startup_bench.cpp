// `previs bench --startup`: where a whole `previs render` spends its time before and after its
// one frame, against the same still rendered and saved in a process that is already started.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "previs/bench/bench.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/core/atmosphere.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/show_file.hpp"
#include "previs/render/headless_renderer.hpp"
#include "previs/render/renderer.hpp"
#include "render_process.hpp"
#include "scratch_folder.hpp"

namespace previs::bench {

namespace {

constexpr int kRuns = 5;

struct StillTimes {
    std::vector<double> wall, cpu;
    std::string renderer;  // the GL's renderer string
};

// The still `previs render` makes (the show's own look at t = 0 from its first camera), rendered,
// read back and saved as PNG `runs` times after one to warm up.
Result<StillTimes> time_still(const BenchOptions& options, const std::filesystem::path& out, int runs) {
    auto show = io::load_show(options.show);
    if (!show) return std::unexpected(show.error());
    const auto camera = io::camera_index(*show, options.show, "");
    if (!camera) return std::unexpected(camera.error());
    auto headless = gl::start_renderer(*show);
    if (!headless) return std::unexpected(headless.error());
    const Frame frame = FrameStep::at(*show, {}, {}, 0.0);
    // As the processes render it: --haze is passed on to them, the look and the samples are theirs.
    const gl::FrameSettings settings{.size = options.size,
                                     .atmosphere = drawn_atmosphere(frame.atmosphere, options.haze)};
    gl::OffscreenTarget target(options.size);
    StillTimes times;
    times.renderer = gl::info().renderer;
    for (int i = 0; i <= runs; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = process_cpu_ms();
        auto drawn =
            headless->renderer.render(*show, frame.spots, show->venue.cameras[*camera], settings, target.framebuffer());
        if (!drawn) return std::unexpected(drawn.error());
        if (auto saved = io::save_image(out, target.read_display()); !saved) return std::unexpected(saved.error());
        if (i == 0) continue;  // the warm-up
        times.wall.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        times.cpu.push_back(process_cpu_ms() - cpu_start);
    }
    return times;
}

}  // namespace

Result<void> run_startup(const BenchOptions& options) {
    const auto scratch = ScratchFolder::create();
    if (!scratch) return std::unexpected(scratch.error());

    // The processes first, while this one holds no GL context of its own.
    std::vector<double> wall, cpu;
    std::vector<std::string> phases;  // in the order the first run marked them
    // By phase: ms since exec, and the phase's own ms and CPU ms (since the last mark).
    std::map<std::string, std::vector<double>> at, own, own_cpu;
    std::vector<double> exit_ms, exit_cpu;  // the last mark to the end of the process
    for (int i = 0; i < kRuns; ++i) {
        auto run = run_render_process(options.show, options.size, options.haze, options.samples,
                                      scratch->path() / "process.png", true);
        if (!run) return std::unexpected(run.error());
        wall.push_back(run->wall_ms);
        cpu.push_back(run->cpu_ms);
        StartupMark last;
        for (const StartupMark& mark : run->marks) {
            if (i == 0) phases.push_back(mark.phase);
            at[mark.phase].push_back(mark.ms);
            own[mark.phase].push_back(mark.ms - last.ms);
            own_cpu[mark.phase].push_back(mark.cpu_ms - last.cpu_ms);
            last = mark;
        }
        exit_ms.push_back(run->wall_ms - last.ms);
        exit_cpu.push_back(run->cpu_ms - last.cpu_ms);
    }
    const auto still = time_still(options, scratch->path() / "still.png", kRuns);
    if (!still) return std::unexpected(still.error());

    std::printf("renderer: %s\n", still->renderer.c_str());
    std::printf("start-up of `previs render %s --size %dx%d`, %d runs, medians in ms:\n", options.show.string().c_str(),
                options.size.x, options.size.y, kRuns);
    std::printf("  %-40s %9s %9s %9s\n", "phase (ends when)", "own", "own CPU", "at");
    for (const std::string& phase : phases)
        std::printf("  %-40s %9.1f %9.1f %9.1f\n", phase.c_str(), median(own[phase]), median(own_cpu[phase]),
                    median(at[phase]));
    std::printf("  %-40s %9.1f %9.1f %9.1f\n", "exit (the process has ended)", median(exit_ms), median(exit_cpu),
                median(wall));
    const double process_ms = median(wall), process_cpu = median(cpu);
    const double still_ms = median(still->wall), still_cpu = median(still->cpu);
    std::printf("whole `previs render` process: median %.1f ms (CPU %.1f ms)\n", process_ms, process_cpu);
    std::printf("the same still in-process (rendered, read back, saved): median %.1f ms (CPU %.1f ms)\n", still_ms,
                still_cpu);
    std::printf("  ratio, whole process to in-process still: %.2f (goal: at most 2); in CPU time %.2f\n",
                process_ms / still_ms, process_cpu / still_cpu);
    return {};
}

}  // namespace previs::bench
