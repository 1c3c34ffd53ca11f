// `previs bench --aa`: the anti-aliasing goal measured on the show itself (too slow for a test): a
// cue drawn at the frame's size at one sample and at --samples (8 unless given), against the same
// frame drawn at 4x the size and box-filtered down; the mean absolute error of the linear luminance
// of each, and their ratio (issue 23's goal: at most a quarter). Two views: the cue from its
// camera, and a close-up of a gobo that cue projects on the floor. Beside them: the same samples
// shading every pixel at every sample (FrameSettings::shade_every_sample), and how far the 4x frame
// is from itself: a second one whose air is sampled with another seed, the noise of the reference's
// own air, under which no picture's error can go.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>

#include "previs/bench/bench.hpp"
#include "previs/core/exposure.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/image.hpp"
#include "previs/core/projector.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/render/context.hpp"
#include "previs/render/headless_renderer.hpp"
#include "previs/render/renderer.hpp"

namespace previs::bench {

namespace {

constexpr int kReferenceScale = 4;  // the reference frame's size, in frames a side
constexpr const char* kCue = "4";   // the demo's cue of purple beams and gobos in haze
constexpr const char* kCamera = "foh";

// The mean over the pixels of |luminance(small) - luminance(reference box-filtered to small's size)|,
// in cd/m^2.
double mean_luminance_error(const Image& small, const Image& reference) {
    const Image filtered = resample(reference, small.width, small.height);
    double error = 0.0;
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) {
            const auto at = [&](const Image& image) {
                return luminance(glm::vec3(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)));
            };
            error += std::abs(double(at(small)) - double(at(filtered)));
        }
    return error / (double(small.width) * small.height);
}

// A camera 3 m in front of (and 2.2 m above) where the first lit spot with a gobo lands on the floor
// (z = 0), looking at it; none where no such spot points down.
std::optional<Camera> gobo_close_up(const Show& show, std::span<const Spot> spots) {
    for (const Spot& s : spots) {
        if (s.intensity <= 0.0f || s.gobo_index >= show.gobos.size() || show.gobos[s.gobo_index].name == "open")
            continue;
        const glm::vec3 axis = glm::normalize(glm::vec3(head_transform(s) * glm::vec4(0, 0, -1, 0)));
        if (axis.z > -0.2f || s.position.z <= 0.0f) continue;
        const glm::vec3 landing = s.position + axis * (-s.position.z / axis.z);
        return Camera{.name = "close-up of " + s.name,
                      .position = landing + glm::vec3(0.0f, -3.0f, 2.2f),
                      .target = landing,
                      .fov_deg = 30.0f};
    }
    return std::nullopt;
}

// Renders the still and reads its linear scene target back, timing the render (to glFinish).
struct Drawn {
    Image scene;
    double ms = 0.0;
};
Result<Drawn> draw(gl::HeadlessRenderer& headless, const Show& show, const StillState& state, const Camera& camera,
                   gl::FrameSettings settings, glm::ivec2 size, int samples, bool shade_every_sample = false,
                   std::uint32_t noise_seed = 0) {
    settings.size = size;
    settings.samples = samples;
    settings.shade_every_sample = shade_every_sample;
    settings.noise_seed = noise_seed;
    gl::OffscreenTarget target(size);
    const auto start = std::chrono::steady_clock::now();
    const auto drawn = headless.renderer.render(show, state.spots, camera, settings, target.framebuffer());
    if (!drawn) return std::unexpected(drawn.error());
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return Drawn{headless.renderer.read_scene(), ms};
}

Result<void> measure(gl::HeadlessRenderer& headless, const Show& show, const StillState& state, const Camera& camera,
                     const gl::FrameSettings& settings, const BenchOptions& options, int samples) {
    const auto reference = draw(headless, show, state, camera, settings, options.size * kReferenceScale, 1);
    if (!reference) return std::unexpected(reference.error());
    const auto one = draw(headless, show, state, camera, settings, options.size, 1);
    if (!one) return std::unexpected(one.error());
    const auto many = draw(headless, show, state, camera, settings, options.size, samples);
    if (!many) return std::unexpected(many.error());
    const auto every = draw(headless, show, state, camera, settings, options.size, samples, true);
    if (!every) return std::unexpected(every.error());
    const auto other = draw(headless, show, state, camera, settings, options.size * kReferenceScale, 1, false, 1);
    if (!other) return std::unexpected(other.error());
    const double one_error = mean_luminance_error(one->scene, reference->scene);
    const double many_error = mean_luminance_error(many->scene, reference->scene);
    const double every_error = mean_luminance_error(every->scene, reference->scene);
    // Two independent noises' difference is sqrt(2) times either's (for normal noise, in the mean too).
    const double floor =
        mean_luminance_error(resample(other->scene, options.size.x, options.size.y), reference->scene) / std::sqrt(2.0);
    std::printf(
        "%s: mean error 1 sample %.5f cd/m^2, %d samples %.5f: ratio %.3f%s; render %.0f ms and %.0f ms "
        "(%.2fx)\n",
        camera.name.c_str(), one_error, samples, many_error, many_error / one_error,
        samples == 8 ? " (goal: at most 0.25)" : "", one->ms, many->ms, many->ms / one->ms);
    std::printf("  every sample shading every pixel: %.5f, ratio %.3f, render %.0f ms (%.2fx)\n", every_error,
                every_error / one_error, every->ms, every->ms / one->ms);
    std::printf("  the 4x frame's own air noise (against its air at another seed, / sqrt 2): %.5f, ratio %.3f\n", floor,
                floor / one_error);
    return {};
}

}  // namespace

Result<void> run_antialiasing(const BenchOptions& options) {
    auto opened = io::open_cue_show(options.show, {}, "");
    if (!opened) return std::unexpected(opened.error());
    const Show& show = opened->show;
    // The demo's cue 4 from FOH; another show's first cue from its first camera.
    const auto cue = io::cue_index(opened->list, opened->cue_file, "cue", kCue);
    const std::size_t cue_at = cue ? *cue : 0;
    const auto foh = io::camera_index(show, options.show, kCamera);
    const auto first = io::camera_index(show, options.show, "");
    if (!foh && !first) return std::unexpected(first.error());
    const Camera& camera = show.venue.cameras[foh ? *foh : *first];
    auto headless = gl::start_renderer(show);
    if (!headless) return std::unexpected(headless.error());
    const StillState state = still_state(show, opened->list, cue_at);
    gl::FrameSettings settings{.shadows = true, .look = options.look};
    settings.atmosphere = drawn_atmosphere(state.atmosphere, options.haze);
    const int samples = options.samples > 1 ? options.samples : 8;

    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), headless->context->platform().c_str());
    std::printf("show: %s, cue %s, %dx%d against %dx%d box-filtered, linear luminance\n", options.show.string().c_str(),
                opened->list.cues[cue_at].number.text().c_str(), options.size.x, options.size.y,
                options.size.x * kReferenceScale, options.size.y * kReferenceScale);
    if (auto ok = measure(*headless, show, state, camera, settings, options, samples); !ok) return ok;
    const auto close_up = gobo_close_up(show, state.spots);
    if (!close_up) {
        std::printf("gobo close-up: no lit spot with a gobo points at the floor in this cue\n");
        return {};
    }
    return measure(*headless, show, state, *close_up, settings, options, samples);
}

}  // namespace previs::bench
