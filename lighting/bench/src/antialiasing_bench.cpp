// `previs bench --aa`: the anti-aliasing goal measured on the show itself (too slow for a test): a
// cue drawn at the frame's size at one sample and at --samples (8 unless given), against the same
// frame drawn at 4x the size and box-filtered down; the mean absolute error of the linear luminance
// of each, and their ratio (issue 23's goal: at most a quarter). Two views: the cue from its
// camera, and a close-up of a gobo that cue projects on the floor. The 4x frame is drawn at
// kReferenceSamples, its air the mean of that many: a single-sample 4x frame's air is as noisy as
// a picture's, and no picture's error can go under its reference's own noise. Beside them: the
// samples drawing the air at every sample (FrameSettings::air_every_sample, as before), each
// reference's own noise (a second one whose air is sampled with another seed), and the ratios
// against the single-sample 4x frame, the yardstick before.
#include <array>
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
// The reference frame's samples (its air's, averaged): its own noise well under what it measures.
constexpr int kReferenceSamples = 4;
constexpr const char* kCue = "4";  // the demo's cue of purple beams and gobos in haze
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
struct Sampling {
    int samples = 1;
    bool shade_every_sample = false;
    bool air_every_sample = false;
    std::uint32_t noise_seed = 0;
};
Result<Drawn> draw(gl::HeadlessRenderer& headless, const Show& show, const StillState& state, const Camera& camera,
                   gl::FrameSettings settings, glm::ivec2 size, Sampling sampling) {
    settings.size = size;
    settings.samples = sampling.samples;
    settings.shade_every_sample = sampling.shade_every_sample;
    settings.air_every_sample = sampling.air_every_sample;
    settings.noise_seed = sampling.noise_seed;
    gl::OffscreenTarget target(size);
    const auto start = std::chrono::steady_clock::now();
    const auto drawn = headless.renderer.render(show, state.spots, camera, settings, target.framebuffer());
    if (!drawn) return std::unexpected(drawn.error());
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return Drawn{headless.renderer.read_scene(), ms};
}

// A reference: the frame drawn at kReferenceScale times the size with `sampling`, box-filtered
// down to the size (kept small: a 4x frame's floats are 400 MB at 1080p).
Result<Image> draw_reference(gl::HeadlessRenderer& headless, const Show& show, const StillState& state,
                             const Camera& camera, const gl::FrameSettings& settings, glm::ivec2 size,
                             Sampling sampling) {
    const auto drawn = draw(headless, show, state, camera, settings, size * kReferenceScale, sampling);
    if (!drawn) return std::unexpected(drawn.error());
    return resample(drawn->scene, size.x, size.y);
}

// A reference's own noise: how far it is from itself drawn with the air at another seed, over
// sqrt 2 (two independent noises' difference is sqrt 2 times either's, for normal noise, in the
// mean too).
double noise_floor(const Image& reference, const Image& other) {
    return mean_luminance_error(other, reference) / std::sqrt(2.0);
}

Result<void> measure(gl::HeadlessRenderer& headless, const Show& show, const StillState& state, const Camera& camera,
                     const gl::FrameSettings& settings, const BenchOptions& options, int samples) {
    const auto started = std::chrono::steady_clock::now();
    // The fair reference: the 4x frame's air is itself one noisy sample, so it is drawn at
    // kReferenceSamples, every sample shading every pixel and drawing the air (the mean of that
    // many air samples; their sub-pixel offsets vanish in the box filter), quieter than what it
    // measures. The single-sample 4x frame, the yardstick before, beside it.
    const Sampling fair{.samples = kReferenceSamples, .shade_every_sample = true, .air_every_sample = true};
    const auto reference = draw_reference(headless, show, state, camera, settings, options.size, fair);
    if (!reference) return std::unexpected(reference.error());
    auto fair_other = fair;
    fair_other.noise_seed = 1;
    const auto reference_other = draw_reference(headless, show, state, camera, settings, options.size, fair_other);
    if (!reference_other) return std::unexpected(reference_other.error());
    const auto single = draw_reference(headless, show, state, camera, settings, options.size, {});
    if (!single) return std::unexpected(single.error());
    const auto single_other = draw_reference(headless, show, state, camera, settings, options.size, {.noise_seed = 1});
    if (!single_other) return std::unexpected(single_other.error());
    const double reference_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    const auto one = draw(headless, show, state, camera, settings, options.size, {});
    if (!one) return std::unexpected(one.error());
    const auto many = draw(headless, show, state, camera, settings, options.size, {.samples = samples});
    if (!many) return std::unexpected(many.error());
    const auto every =
        draw(headless, show, state, camera, settings, options.size, {.samples = samples, .air_every_sample = true});
    if (!every) return std::unexpected(every.error());
    const auto errors = [&](const Image& against) {
        return std::array<double, 3>{mean_luminance_error(one->scene, against),
                                     mean_luminance_error(many->scene, against),
                                     mean_luminance_error(every->scene, against)};
    };
    const auto e = errors(*reference);
    const auto old = errors(*single);
    std::printf(
        "%s: mean error 1 sample %.5f cd/m^2, %d samples %.5f: ratio %.3f%s; render %.0f ms and %.0f ms "
        "(%.2fx)\n",
        camera.name.c_str(), e[0], samples, e[1], e[1] / e[0], samples == 8 ? " (goal: at most 0.25)" : "", one->ms,
        many->ms, many->ms / one->ms);
    std::printf("  every sample drawing the air (as before): %.5f, ratio %.3f, render %.0f ms (%.2fx)\n", e[2],
                e[2] / e[0], every->ms, every->ms / one->ms);
    std::printf(
        "  the reference's own air noise (the 4x frame at %d samples against its air at another seed, / sqrt 2): "
        "%.5f, ratio %.3f\n",
        kReferenceSamples, noise_floor(*reference, *reference_other), noise_floor(*reference, *reference_other) / e[0]);
    std::printf(
        "  against the single-sample 4x frame (the yardstick before): 1 sample %.5f, %d samples %.5f: ratio %.3f; "
        "the air every sample ratio %.3f; its own air noise %.5f, ratio %.3f\n",
        old[0], samples, old[1], old[1] / old[0], old[2] / old[0], noise_floor(*single, *single_other),
        noise_floor(*single, *single_other) / old[0]);
    std::printf("  the four 4x frames took %.0f s\n", reference_s);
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
