// What the headless commands share: the show loaded, a headless context and a renderer ready.
#pragma once

#include <filesystem>
#include <memory>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/renderer.hpp"

namespace previs::app {

struct Headless {
    Show show;
    std::unique_ptr<gl::Context> context;
    gl::Renderer renderer;
};

Result<Headless> open_headless(const std::filesystem::path& show_file);

}  // namespace previs::app
