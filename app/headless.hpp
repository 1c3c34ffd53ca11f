// What the headless commands share: the show loaded, a headless context and a renderer ready, and
// cameras looked up by name with one-line errors.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "previs/core/atmosphere.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/headless_renderer.hpp"
#include "previs/render/renderer.hpp"

namespace previs::app {

struct Headless {
    Show show;
    std::unique_ptr<gl::Context> context;  // before the renderer: it outlives the renderer's GL objects
    gl::Renderer renderer;
};

// `ev` (--ev): the exposure to render with instead of the show's.
Result<Headless> open_headless(const std::filesystem::path& show_file, std::optional<float> ev = {});

using gl::HeadlessRenderer;
using gl::start_renderer;

// The frame just rendered into `target` saved as `file`'s extension asks: PNG and JPEG the
// tone-mapped display values; EXR the linear scene, exposed (1.0 = display white before the tone
// curve) when `exposed` (the lit and the haze views, whose values are luminances).
Result<void> save_frame(const std::filesystem::path& file, const gl::OffscreenTarget& target,
                        const gl::Renderer& renderer, const Show& show, bool exposed);

// A camera by name (empty: the first), with a one-line error naming the show file.
using io::camera_index;

}  // namespace previs::app
