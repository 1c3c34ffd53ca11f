// A headless context and a renderer with a show loaded: where every headless command and
// benchmark starts.
#pragma once

#include <functional>
#include <future>
#include <memory>
#include <string_view>
#include <type_traits>
#include <utility>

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

// The context and the programs with no show loaded yet (Renderer::load), for a command that reads
// its show on another thread meanwhile (start_renderer_while, below); `phase_done` as above, without the last.
Result<HeadlessRenderer> start_empty_renderer(const std::function<void(std::string_view)>& phase_done = {});

// `read()` (the show's files read and checked) run on another thread while this one starts the
// context and builds the programs: on llvmpipe, EGL loading the driver takes longer than reading the
// demo, and a farm's shard or a review script's still pays both at every start. Both results; the
// caller reports the read's error first (it names the user's file) and loads the show it read.
template <class Read>
std::pair<std::invoke_result_t<Read&>, Result<HeadlessRenderer>> start_renderer_while(
    Read read, const std::function<void(std::string_view)>& phase_done = {}) {
    auto reading = std::async(std::launch::async, std::move(read));
    auto started = start_empty_renderer(phase_done);
    return {reading.get(), std::move(started)};
}

}  // namespace previs::gl
