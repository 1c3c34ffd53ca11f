#include <algorithm>
#include <array>
#include <chrono>
#include <optional>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_rig.hpp"
#include "bench_show.hpp"
#include "previs/bench/bench.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/show_file.hpp"
#include "previs/render/renderer.hpp"

namespace previs::bench {

namespace {

// "clear (the generated rig's)", "10 % haze (the show's)", "30 % haze (--haze)".
std::string air_description(const Atmosphere& drawn, std::optional<float> haze, bool generated) {
    char percent[32];
    std::snprintf(percent, sizeof percent, "%g %% haze", double(drawn.haze_percent));
    const std::string amount = drawn.clear() ? "clear" : percent;
    if (haze) return amount + " (--haze)";
    return amount + (generated ? " (the generated rig's; --haze P for haze)" : " (the show's and its hazers')");
}

}  // namespace

Result<void> run_frames(const BenchOptions& options) {
    auto opened = open_show(options.show);
    if (!opened) return std::unexpected(opened.error());
    gl::Renderer& renderer = opened->headless.renderer;
    if (options.fixtures > 0) {
        if (auto library = io::add_gobo_library(opened->show); !library) return library;
        // The generated rig replaces the show's, so that N means N spots.
        generate_bench_rig(opened->show, options.fixtures, options.overlap, options.cells);
        renderer.load(opened->show);
    }
    const Show& show = opened->show;
    const Frame look = FrameStep::at(show, {}, {}, 0.0);
    const std::vector<Spot>& spots = look.spots;
    gl::OffscreenTarget target(options.size);
    const gl::FrameSettings settings{.size = options.size,
                                     .shadows = options.shadows,
                                     .bodies = options.bodies,
                                     .look = options.look,
                                     .atmosphere = drawn_atmosphere(look.atmosphere, options.haze),
                                     .samples = options.samples};
    const Camera& camera = show.camera(0);
    // First, so that no figure is read without the air it was measured in.
    std::printf("air: %s\n", air_description(settings.atmosphere, options.haze, options.fixtures > 0).c_str());
    std::fflush(stdout);

    // A frame is timed from its first command until the GPU has finished it (glFinish), so the
    // figure is the whole cost of a frame, not the time to queue it.
    auto frame = [&]() -> Result<void> {
        const auto drawn = renderer.render(show, spots, camera, settings, target.framebuffer());
        glFinish();
        if (!drawn) return std::unexpected(drawn.error());
        return {};
    };
    // Then, separately, where the time goes: each pass timed on the GPU, median over the frames.
    const auto profile_passes = [&]() -> Result<void> {
        gl::FrameSettings profiled = settings;
        profiled.profile = true;
        std::array<std::vector<double>, gl::FrameStats::pass_count> ms;
        for (int i = 0; i < std::max(3, options.frames / 4); ++i) {
            const auto stats = renderer.render(show, spots, camera, profiled, target.framebuffer());
            if (!stats) return std::unexpected(stats.error());
            for (std::size_t p = 0; p < ms.size(); ++p) ms[p].push_back(stats->pass_ms[p]);
        }
        std::printf("passes (median ms):");
        for (std::size_t p = 0; p < ms.size(); ++p) {
            std::sort(ms[p].begin(), ms[p].end());
            std::printf(" %s %.2f", std::string(gl::pass_name(gl::FrameStats::Pass(p))).c_str(),
                        percentile(ms[p], 0.5));
        }
        std::printf("\n");
        return {};
    };
    for (int i = 0; i < 3; ++i)  // warm-up: shader compilation, uploads, shadow maps
        if (auto drawn = frame(); !drawn) return drawn;
    std::vector<double> ms;
    for (int i = 0; i < options.frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        if (auto drawn = frame(); !drawn) return drawn;
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), opened->headless.context->platform().c_str());
    const std::string bars =
        options.fixtures > 0 && options.cells > 1
            ? ": " + std::to_string(options.fixtures) + " fixtures of " + std::to_string(options.cells) + " cells"
            : "";
    // The display transform and the samples only where they are not the defaults.
    std::string extras;
    if (options.look != gl::DisplayLook::standard)
        extras += ", look " + std::string(gl::display_look_name(options.look));
    if (options.samples > 1) extras += ", " + std::to_string(options.samples) + " samples";
    std::printf("show: %s, %zu spots%s%s, shadows %s, haze %g %%, %dx%d, %d frames%s\n", options.show.string().c_str(),
                spots.size(),
                options.fixtures == 0 ? ""
                : options.overlap     ? " (generated, overlapping"
                                      : " (generated, spread",
                options.fixtures == 0 ? "" : (bars + ")").c_str(), options.shadows ? "cached" : "off",
                double(settings.atmosphere.haze_percent), options.size.x, options.size.y, options.frames,
                extras.c_str());
    std::printf("median %.3f ms\np95 %.3f ms\n", percentile(ms, 0.5), percentile(ms, 0.95));
    return profile_passes();
}

}  // namespace previs::bench
