// A whole `previs render` process as a user runs it, from exec to exit: what `previs bench
// --stills` and `--startup` set against the same still rendered in-process.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "previs/bench/startup_trace.hpp"
#include "previs/core/result.hpp"

namespace previs::bench {

struct RenderProcess {
    double wall_ms = 0.0;            // exec to exit
    double cpu_ms = 0.0;             // its user and system time, every thread (llvmpipe's too)
    std::vector<StartupMark> marks;  // with `traced`: its start-up phases (startup_trace.hpp)
};

// `previs render SHOW --out OUT --size WxH [--haze H] [--samples N]` (N above 1), run by this
// executable, so that it renders what the in-process still it is set against renders; with
// `traced`, under PREVIS_STARTUP_TRACE, its marks read from its stderr.
Result<RenderProcess> run_render_process(const std::filesystem::path& show, glm::ivec2 size, std::optional<float> haze,
                                         int samples, const std::filesystem::path& out, bool traced = false);

}  // namespace previs::bench
