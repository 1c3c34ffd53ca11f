// What every benchmark starts from: the show read and a headless renderer with it loaded.
#pragma once

#include <filesystem>
#include <optional>

#include "previs/core/atmosphere.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/render/headless_renderer.hpp"

namespace previs::bench {

struct BenchShow {
    Show show;
    gl::HeadlessRenderer headless;
};
Result<BenchShow> open_show(const std::filesystem::path& file);

}  // namespace previs::bench
