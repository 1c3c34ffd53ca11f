#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "headless.hpp"

namespace previs::app {

int run_bench(const BenchOptions& options) {
    auto headless = open_headless(options.show);
    if (!headless) {
        std::cerr << "previs: " << headless.error().message << "\n";
        return EXIT_FAILURE;
    }
    const Show& show = headless->show;
    gl::OffscreenTarget target(options.size);
    const gl::FrameSettings settings{.size = options.size};
    const Camera& camera = show.venue.cameras.front();

    // A frame is timed from its first command until the GPU has finished it (glFinish), so the
    // figure is the whole cost of a frame, not the time to queue it.
    auto frame = [&] {
        headless->renderer.render(show, camera, settings, target.framebuffer());
        glFinish();
    };
    for (int i = 0; i < 3; ++i) frame();  // warm-up: shader compilation, first uploads
    std::vector<double> ms;
    for (int i = 0; i < options.frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        frame();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    const auto percentile = [&](double p) {
        return ms[std::min(ms.size() - 1, std::size_t(p * double(ms.size() - 1) + 0.5))];
    };
    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), headless->context->platform().c_str());
    std::printf("show: %s, %zu spots, %dx%d, %d frames\n", options.show.string().c_str(),
                show.spots.size(), options.size.x, options.size.y, options.frames);
    std::printf("median %.3f ms\np95 %.3f ms\n", percentile(0.5), percentile(0.95));
    return EXIT_SUCCESS;
}

}  // namespace previs::app
