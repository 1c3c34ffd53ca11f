// `previs bench --stills`: how many cue stills a second, as `previs stills` renders and saves them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "previs/bench/bench.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/render/headless_renderer.hpp"
#include "previs/render/renderer.hpp"
#include "render_process.hpp"
#include "scratch_folder.hpp"

namespace previs::bench {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The show's cues as stills from its first camera, shadows on, one after another, in a renderer of
// their own: what it keeps from one still to the next (the shadow maps of the heads that did not
// move) is what `previs stills` keeps.
class CueStills {
public:
    CueStills(const BenchOptions& options, const io::CueShow& opened, const Camera& camera, gl::Renderer& renderer)
        : opened_(opened),
          camera_(camera),
          haze_(options.haze),
          renderer_(renderer),
          target_(options.size),
          settings_{.size = options.size, .shadows = true, .samples = options.samples} {}

    // The still of the k-th cue of the run: cue after cue, round the list, as `previs stills`
    // goes (the heads move, so shadow maps are redrawn).
    Result<void> render(int k) { return render_cue(std::size_t(k) % cue_count()); }
    Result<void> render_cue(std::size_t cue) {
        const auto drawn = draw_cue(cue, false);
        if (!drawn) return std::unexpected(drawn.error());
        return {};
    }
    // The same, its passes profiled (FrameStats::edge_share among them).
    Result<gl::FrameStats> profile_cue(std::size_t cue) { return draw_cue(cue, true); }
    // Every cue once, untimed: compiles every program variant its optics need and uploads all.
    Result<void> warm_up() {
        for (std::size_t i = 0; i < cue_count(); ++i)
            if (auto drawn = render_cue(i); !drawn) return drawn;
        return {};
    }
    DisplayImage read() const { return target_.read_display(); }
    std::size_t cue_count() const { return opened_.list.cues.size(); }

private:
    Result<gl::FrameStats> draw_cue(std::size_t cue, bool profile) {
        const StillState state = still_state(opened_.show, opened_.list, cue);
        settings_.atmosphere = drawn_atmosphere(state.atmosphere, haze_);
        gl::FrameSettings settings = settings_;
        settings.profile = profile;
        return renderer_.render(opened_.show, state.spots, camera_, settings, target_.framebuffer());
    }

    const io::CueShow& opened_;
    const Camera& camera_;
    std::optional<float> haze_;
    gl::Renderer& renderer_;
    gl::OffscreenTarget target_;
    gl::FrameSettings settings_;
};

// Each still timed from its playback state to the finished frame (glFinish), then to the image in
// memory, then saved (encoded and written whole), one after the other: a readback's cost differs
// a lot between drivers. The ms of each, and one still per cue for the PNG settings.
struct SerialTimes {
    std::vector<double> rendered, read, saved;
    std::vector<DisplayImage> samples;
};
Result<SerialTimes> time_serial(CueStills& stills, int frames, const std::filesystem::path& scratch) {
    SerialTimes times;
    for (int i = 0; i < frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        if (auto drawn = stills.render(i); !drawn) return std::unexpected(drawn.error());
        glFinish();
        times.rendered.push_back(ms_since(start));
        DisplayImage image = stills.read();
        times.read.push_back(ms_since(start));
        if (auto ok = io::save_image(scratch / "serial.png", image); !ok) return std::unexpected(ok.error());
        times.saved.push_back(ms_since(start));
        if (times.samples.size() < stills.cue_count()) times.samples.push_back(std::move(image));
    }
    return times;
}

// The same stills at `many` and at one sample, rendered in turns (each timed to glFinish), so that
// both see the same minutes of a shared machine: its speed drifts by more than a phase of the one
// apart from a phase of the other would show. Each in its own renderer, so that each redraws the
// shadow maps of the heads that moved since its last still, as `previs stills` does (in one
// renderer the second of a turn found them drawn by the first). The ms of each, per still.
struct SampleTimes {
    std::vector<double> one, many;
};
Result<SampleTimes> time_samples_in_turns(CueStills& many, CueStills& one, int frames) {
    SampleTimes times;
    for (int i = 0; i < frames; ++i)
        for (CueStills* stills : {&many, &one}) {
            const auto start = std::chrono::steady_clock::now();
            if (auto drawn = stills->render(i); !drawn) return std::unexpected(drawn.error());
            glFinish();
            (stills == &one ? times.one : times.many).push_back(ms_since(start));
        }
    return times;
}

// As `previs stills` runs: each still handed to the image saver, encoded and written while the
// next renders; the ms per still over the whole run.
Result<double> time_pipelined(CueStills& stills, int frames, const std::filesystem::path& scratch) {
    io::ImageSaver saver;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
        if (auto drawn = stills.render(i); !drawn) return std::unexpected(drawn.error());
        if (auto ok = saver.submit(scratch / ("still-" + std::to_string(i % 4) + ".png"), stills.read()); !ok)
            return std::unexpected(ok.error());
    }
    if (auto ok = saver.finish(); !ok) return std::unexpected(ok.error());
    return ms_since(start) / frames;
}

// A whole process, start-up included, against the same still in this one: the median of 3 runs.
Result<double> time_processes(const BenchOptions& options, const std::filesystem::path& scratch) {
    std::vector<double> process;
    for (int i = 0; i < 3; ++i) {
        auto run =
            run_render_process(options.show, options.size, options.haze, options.samples, scratch / "process.png");
        if (!run) return std::unexpected(run.error());
        process.push_back(run->wall_ms);
    }
    return median(process);
}

void print_timings(const BenchOptions& options, const io::CueShow& opened, const Camera& camera,
                   const gl::HeadlessRenderer& headless, const SerialTimes& serial, double pipelined,
                   double process_ms) {
    const double rendered_ms = median(serial.rendered), read_ms = median(serial.read), saved_ms = median(serial.saved);
    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), headless.context->platform().c_str());
    char haze[32] = "each cue's";  // the show's and what the cue's hazers add
    if (options.haze) std::snprintf(haze, sizeof haze, "%g %%", double(*options.haze));
    std::printf("show: %s, %zu spots, %zu cues (%s), camera %s, shadows on, haze %s, %dx%d, %d stills, %d sample%s\n",
                options.show.string().c_str(), opened.show.rig.fixtures.size(), opened.list.cues.size(),
                opened.cue_file.string().c_str(), camera.name.c_str(), haze, options.size.x, options.size.y,
                options.frames, options.samples, options.samples == 1 ? "" : "s");
    std::printf("rendered (no readback):        median %8.1f ms per still, %.2f stills/s\n", rendered_ms,
                1000.0 / rendered_ms);
    std::printf("with readback to an image:     median %8.1f ms per still, %.2f stills/s\n", read_ms, 1000.0 / read_ms);
    std::printf("then saved, one after another: median %8.1f ms per still\n", saved_ms);
    std::printf("saved as `previs stills` does: %15.1f ms per still, %.2f stills/s (encoding beside rendering)\n",
                pipelined, 1000.0 / pipelined);
    std::printf("  ratio to rendered, no readback: %.2f (goal: at most 1.15)\n", pipelined / rendered_ms);
    std::printf("whole `previs render` process: median %8.1f ms (3 runs)\n", process_ms);
    std::printf("  ratio to the same still saved in-process: %.2f (goal: at most 2)\n", process_ms / saved_ms);
}

// The sample stills encoded with each PNG filter and zlib level: the median time and mean size.
Result<void> print_png_settings(const std::vector<DisplayImage>& samples) {
    std::printf("PNG encoding of %zu stills (used: zlib level %d, filters 0x%x):\n", samples.size(),
                io::kPngSettings.level, io::kPngSettings.filter);
    const std::pair<const char*, int> filters[] = {
        {"all (libpng picks per row)", 0xf8}, {"paeth", 0x80}, {"sub", 0x10}, {"up", 0x20}, {"none", 0x08}};
    for (const auto& [filter_name, filter] : filters)
        for (const int level : {1, 3, 6, 9}) {
            std::vector<double> times;
            double bytes = 0;
            for (const DisplayImage& image : samples) {
                const auto start = std::chrono::steady_clock::now();
                auto encoded = io::encode_image("still.png", image, {.level = level, .filter = filter});
                if (!encoded) return std::unexpected(encoded.error());
                times.push_back(ms_since(start));
                bytes += double(encoded->size());
            }
            std::printf("  filter %-27s level %d: median %6.1f ms, mean %6.0f KiB\n", filter_name, level, median(times),
                        bytes / double(samples.size()) / 1024.0);
        }
    return {};
}

}  // namespace

Result<void> run_stills(const BenchOptions& options) {
    auto opened = io::open_cue_show(options.show, {}, "");
    if (!opened) return std::unexpected(opened.error());
    const auto first_camera = io::camera_index(opened->show, options.show, "");
    if (!first_camera) return std::unexpected(first_camera.error());
    const Camera& camera = opened->show.camera(*first_camera);
    auto headless = gl::start_renderer(opened->show);
    if (!headless) return std::unexpected(headless.error());
    CueStills stills(options, *opened, camera, headless->renderer);
    const auto scratch = ScratchFolder::create();
    if (!scratch) return std::unexpected(scratch.error());

    if (auto warm = stills.warm_up(); !warm) return warm;
    const auto serial = time_serial(stills, options.frames, scratch->path());
    if (!serial) return std::unexpected(serial.error());
    const auto pipelined = time_pipelined(stills, options.frames, scratch->path());
    if (!pipelined) return std::unexpected(pipelined.error());
    const auto process_ms = time_processes(options, scratch->path());
    if (!process_ms) return std::unexpected(process_ms.error());

    print_timings(options, *opened, camera, *headless, *serial, *pipelined, *process_ms);
    if (options.samples > 1) {
        // The same stills at one sample, for the cost of anti-aliasing side by side.
        BenchOptions single = options;
        single.samples = 1;
        auto single_renderer = gl::Renderer::create();
        if (!single_renderer) return std::unexpected(single_renderer.error());
        single_renderer->load(opened->show);
        CueStills one(single, *opened, camera, *single_renderer);
        if (auto warm = one.warm_up(); !warm) return warm;
        const auto turns = time_samples_in_turns(stills, one, options.frames);
        if (!turns) return std::unexpected(turns.error());
        const double one_ms = median(turns->one), many_ms = median(turns->many);
        std::printf(
            "anti-aliasing, the two rendered in turns: at 1 sample median %.1f ms, at %d samples %.1f ms: "
            "ratio %.2f%s\n",
            one_ms, options.samples, many_ms, many_ms / one_ms, options.samples == 8 ? " (goal: at most 4)" : "");
        // What the later samples cost follows the share of the picture they shade again.
        std::vector<double> edges;
        for (std::size_t i = 0; i < stills.cue_count(); ++i) {
            const auto stats = stills.profile_cue(i);
            if (!stats) return std::unexpected(stats.error());
            edges.push_back(100.0 * stats->edge_share);
        }
        std::sort(edges.begin(), edges.end());
        std::printf("  the later samples shade again %.1f %% of the pixels (median of the cues; %.1f to %.1f %%)\n",
                    median(edges), edges.front(), edges.back());
    }
    return print_png_settings(serial->samples);
}

}  // namespace previs::bench
