#include "previs/render/headless_renderer.hpp"

namespace previs::gl {

Result<HeadlessRenderer> start_empty_renderer(const std::function<void(std::string_view)>& phase_done) {
    const auto done = [&](std::string_view phase) {
        if (phase_done) phase_done(phase);
    };
    auto context = create_headless_context();
    if (!context) return std::unexpected(context.error());
    enable_debug_output();
    done("GL context");
    auto renderer = Renderer::create();
    if (!renderer) return std::unexpected(renderer.error());
    done("programs built");
    return HeadlessRenderer{std::move(*context), std::move(*renderer)};
}

Result<HeadlessRenderer> start_renderer(const Show& show, const std::function<void(std::string_view)>& phase_done) {
    auto started = start_empty_renderer(phase_done);
    if (!started) return started;
    started->renderer.load(show);
    if (phase_done) phase_done("venue and gobos uploaded");
    return started;
}

}  // namespace previs::gl
