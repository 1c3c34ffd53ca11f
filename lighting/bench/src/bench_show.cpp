#include "bench_show.hpp"

#include "previs/io/show_file.hpp"

namespace previs::bench {

Result<BenchShow> open_show(const std::filesystem::path& file) {
    auto show = io::load_show(file);
    if (!show) return std::unexpected(show.error());
    auto headless = gl::start_renderer(*show);
    if (!headless) return std::unexpected(headless.error());
    return BenchShow{std::move(*show), std::move(*headless)};
}

}  // namespace previs::bench
