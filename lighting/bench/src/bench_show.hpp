// What every benchmark starts from: the show read and a headless renderer with it loaded, and
// the air its frames are drawn in.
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

// The frame's own air, or with --haze that much haze in all whatever the show and its hazers
// hold, as `previs render` draws it (app's drawn_atmosphere), so a bench times the frames a
// reviewer asking for that haze sees.
Atmosphere drawn_air(const Atmosphere& frame, std::optional<float> haze_percent);

}  // namespace previs::bench
