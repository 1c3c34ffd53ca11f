#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "headless.hpp"
#include "previs/core/text.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/bench/startup_trace.hpp"
#include "previs/core/exposure.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

std::filesystem::path demo_show() {
    if (const char* dir = std::getenv("PREVIS_DATA_DIR")) return std::filesystem::path(dir) / "venues/demo/show.json";
    return std::filesystem::path(PREVIS_DATA_DIR) / "venues/demo/show.json";
}

Result<Headless> open_headless(const std::filesystem::path& show_file, std::optional<float> ev) {
    auto [show, started] = gl::start_renderer_while([&] { return io::load_show(show_file); }, bench::mark_startup);
    if (!show) return std::unexpected(show.error());
    bench::mark_startup("show read");
    if (!started) return std::unexpected(started.error());
    if (ev) show->exposure_ev100 = *ev;
    started->renderer.load(*show);
    bench::mark_startup("venue and gobos uploaded");
    return Headless{std::move(*show), std::move(started->context), std::move(started->renderer)};
}

Result<void> save_frame(const std::filesystem::path& file, const gl::OffscreenTarget& target,
                        const gl::Renderer& renderer, const Show& show, bool exposed) {
    const auto encoding = io::encoding_for(file);
    if (!encoding) return std::unexpected(encoding.error());
    if (*encoding == io::ImageEncoding::display8) {
        const DisplayImage image = target.read_display();
        bench::mark_startup("frame drawn and read back");
        return io::save_image(file, image);
    }
    Image image = renderer.read_scene();
    if (exposed) {
        const float exposure = exposure_from_ev100(show.exposure_ev100);
        for (float& v : image.pixels) v *= exposure;
    }
    return io::save_image(file, image);
}

int run_render(const RenderOptions& options) {
    bench::mark_startup("command started (loader, options)");
    // Check everything that can be wrong with the request before any work is done.
    if (const auto encoding = io::encoding_for(options.out); !encoding) return failure(encoding.error().message);
    const auto view = gl::parse_view_mode(options.view);
    if (!view) return failure("--view: unknown view " + in_quotes(options.view) + " (lit, uv, gobo, clip or haze)");
    auto headless = open_headless(options.show, options.ev);
    if (!headless) return failure(headless.error().message);
    const Show& show = headless->show;

    const auto camera_found = camera_index(show, options.show, options.camera);
    if (!camera_found) return failure(camera_found.error().message);
    const std::size_t camera = *camera_found;
    // The show's own look at t = 0, as every command steps a frame.
    const Frame frame = FrameStep::at(show, {}, {}, 0.0);
    const std::vector<Spot>& spots = frame.spots;
    gl::FrameSettings settings{.size = options.size,
                               .view = *view,
                               .look = options.look,
                               .atmosphere = drawn_atmosphere(frame.atmosphere, options.haze),
                               .samples = options.samples};
    if (!options.spot.empty()) {
        std::size_t i = 0;
        while (i < spots.size() && spots[i].name != options.spot) ++i;
        if (i == spots.size()) return failure(options.show.string() + ": unknown fixture " + in_quotes(options.spot));
        settings.debug_spot = i;
    }
    print_import_losses(show, options.verbose);

    gl::OffscreenTarget target(options.size);
    if (auto drawn = headless->renderer.render(show, spots, show.camera(camera), settings, target.framebuffer());
        !drawn)
        return failure(drawn.error().message);
    bench::mark_startup("frame submitted");
    // The haze view's values are luminances as the lit view's are: an EXR of it is exposed too.
    const bool exposed = *view == gl::ViewMode::lit || *view == gl::ViewMode::haze;
    if (auto saved = save_frame(options.out, target, headless->renderer, show, exposed); !saved)
        return failure(saved.error().message);
    bench::mark_startup("saved");
    std::cout << options.out.string() << "\n";
    return EXIT_SUCCESS;
}

int print_gl_info() {
    auto context = gl::create_headless_context();
    if (!context) return failure(context.error().message);
    const gl::Info info = gl::info();
    std::cout << "platform: " << (*context)->platform() << "\nvendor: " << info.vendor
              << "\nrenderer: " << info.renderer << "\nversion: " << info.version << "\n";
    return EXIT_SUCCESS;
}

}  // namespace previs::app
