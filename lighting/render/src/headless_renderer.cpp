#include "previs/render/headless_renderer.hpp"

namespace previs::gl {

Result<HeadlessRenderer> start_renderer(const Show& show) {
    auto context = create_headless_context();
    if (!context) return std::unexpected(context.error());
    enable_debug_output();
    auto renderer = Renderer::create();
    if (!renderer) return std::unexpected(renderer.error());
    renderer->load(show);
    return HeadlessRenderer{std::move(*context), std::move(*renderer)};
}

}  // namespace previs::gl
