// A headless context and a renderer with a show loaded: where every headless command and
// benchmark starts.
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"

namespace previs::gl {

struct HeadlessRenderer {
    std::unique_ptr<Context> context;  // before the renderer: it outlives the renderer's GL objects
    Renderer renderer;
};

// For a show read (and checked) already. `phase_done`, when given, is told as each step ends
// ("GL context", "programs built", "venue and gobos uploaded"): `previs bench --startup`'s marks.
Result<HeadlessRenderer> start_renderer(const Show& show, const std::function<void(std::string_view)>& phase_done = {});

}  // namespace previs::gl
