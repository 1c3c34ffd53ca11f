// `previs replay`: the cue list played in the window in real time, or headless as an image sequence
// (frame k at t = k / fps of replay_timeline, exact and repeatable), one moment of it, or a video.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "cue_render.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/exposure.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

using io::decimal, io::encode_video, io::find_on_path, io::frame_name, io::kMaxFrames, io::make_out_folder,
    io::remove_stale_frames;

namespace {

// Without --out: the window, GO pressed at start. Its options apply only headless.
int replay_in_window(const ReplayOptions& options) {
    const std::pair<const char*, bool> headless_only[] = {{"--from", !options.from.empty()},
                                                          {"--to", !options.to.empty()},
                                                          {"--camera", !options.camera.empty()},
                                                          {"--video", !options.video.empty()},
                                                          {"--at", options.at.has_value()}};
    for (const auto& [name, given] : headless_only)
        if (given) return failure(std::string(name) + ": only with --out (the window plays the whole list live)");
    if (options.haze) return failure("--haze: only with --out (in the window the Stage panel sets the haze)");
    // The list checked here, so that a missing or bad cue file is the same one line as headless.
    if (auto opened = open_cue_show(options.show, options.cues, "--cues"); !opened)
        return failure(opened.error().message);
    WindowOptions window;
    window.show = options.show;
    window.cues = options.cues;
    window.network = options.network;
    window.go = true;
    window.ev = options.ev;
    return run_window(window);
}

// A checked headless request: the show and its list, the camera, the cues played and the timeline.
struct ReplayPlan {
    CueShow opened;
    std::size_t camera = 0;
    std::size_t from = 0, to = 0;
    Timeline timeline;
    int count = 0;                 // frames of the sequence (with --at: unused)
    std::filesystem::path ffmpeg;  // with --video
};

// What is wrong with --at, --video and their ffmpeg, before the show is read; the ffmpeg to run.
Result<std::filesystem::path> check_outputs(const ReplayOptions& options) {
    if (options.at && !options.video.empty()) return fail("--video: not with --at (--at renders one image)");
    if (options.at)
        if (const auto e = io::encoding_for(options.out); !e) return fail("--out: " + e.error().message);
    std::filesystem::path ffmpeg;
    if (!options.video.empty()) {
        ffmpeg = find_on_path("ffmpeg");
        if (ffmpeg.empty()) return fail("--video: ffmpeg is not installed (apt-get install ffmpeg)");
        if (!options.video.has_extension())
            return fail("--video: " + options.video.string() +
                        " has no extension (ffmpeg picks the format by it: .mp4)");
    }
    return ffmpeg;
}

// Everything that can be wrong with the request, found before the first frame.
Result<ReplayPlan> plan_replay(const ReplayOptions& options) {
    auto ffmpeg = check_outputs(options);
    if (!ffmpeg) return std::unexpected(ffmpeg.error());
    auto opened = open_cue_show(options.show, options.cues, "--cues", options.ev);
    if (!opened) return std::unexpected(opened.error());
    const CueList& list = opened->list;
    const auto camera = camera_index(opened->show, options.show, options.camera);
    if (!camera) return std::unexpected(camera.error());
    const auto from =
        options.from.empty() ? Result<std::size_t>(0) : cue_index(list, opened->cue_file, "--from", options.from);
    if (!from) return std::unexpected(from.error());
    const auto to = options.to.empty() ? Result<std::size_t>(list.cues.size() - 1)
                                       : cue_index(list, opened->cue_file, "--to", options.to);
    if (!to) return std::unexpected(to.error());
    if (*from > *to)
        return fail("--from: cue " + list.cues[*from].number.text() + " comes after --to cue " +
                    list.cues[*to].number.text());

    Timeline timeline = replay_timeline(list, *from, *to, options.hold_s);
    if (options.at && *options.at > timeline.end_s)
        return fail("--at: " + decimal(*options.at) + " s is past the end of the timeline (" + decimal(timeline.end_s) +
                    " s)");
    // A small epsilon: 6.0 s at 10 fps is 60 frames past the first even if end_s came out 5.9999999.
    const double last = std::floor(timeline.end_s * options.fps + 1e-9);
    if (!options.at && last + 1 > kMaxFrames)
        return fail("--fps: " + decimal(last + 1) + " frames are more than frame-NNNNN.png numbers (" +
                    std::to_string(kMaxFrames) + "); lower --fps or --hold");
    return ReplayPlan{std::move(*opened), *camera, *from, *to, std::move(timeline), int(last) + 1, std::move(*ffmpeg)};
}

// Renders a frame of the plan's show from its camera into the target.
class ReplayRender {
public:
    ReplayRender(const ReplayOptions& options, const ReplayPlan& plan, HeadlessRenderer& headless)
        : show_(plan.opened.show),
          view_(show_.venue.cameras[plan.camera]),
          haze_(options.haze),
          headless_(headless),
          target_(options.size),
          settings_{.size = options.size} {}

    Result<void> operator()(const Frame& frame) {
        settings_.atmosphere = drawn_atmosphere(frame.atmosphere, haze_);
        auto drawn = headless_.renderer.render(show_, frame.spots, view_, settings_, target_.framebuffer());
        if (!drawn) return std::unexpected(drawn.error());
        return {};
    }
    const gl::OffscreenTarget& target() const { return target_; }
    HeadlessRenderer& headless() { return headless_; }

private:
    const Show& show_;
    const Camera& view_;
    std::optional<float> haze_;
    HeadlessRenderer& headless_;
    gl::OffscreenTarget target_;
    gl::FrameSettings settings_;
};

// --at: exactly the frame a sequence has at this time: the same state, the same spots.
int render_moment(const ReplayOptions& options, const ReplayPlan& plan, const CueList& played, ReplayRender& render) {
    const Show& show = plan.opened.show;
    const double t = *options.at;
    if (auto drawn = render(options.instant ? FrameStep::at(show, played, plan.timeline.events, t)
                                            : FrameStep::replayed(show, played, plan.timeline.events, t, options.fps));
        !drawn)
        return failure(drawn.error().message);
    if (auto saved = save_frame(options.out, render.target(), render.headless().renderer, show, true); !saved)
        return failure(saved.error().message);
    std::cout << options.out.string() << "\n";
    return EXIT_SUCCESS;
}

// The sequence's frames rendered and saved into --out, until done or stopped; the frames written.
Result<std::size_t> render_sequence(const ReplayOptions& options, const ReplayPlan& plan, const CueList& played,
                                    ReplayRender& render, const StopOnSignal& stop) {
    const Show& show = plan.opened.show;
    io::ImageSaver saver;  // encodes and writes a frame while the next one renders
    const auto write_failed = [&](const Error& error) {
        return fail(error.message + " (" + std::to_string(saver.saved()) + " frames written before it)");
    };
    ProgressBar bar("replay", std::size_t(plan.count));
    // The heads move from frame to frame as in the window (FrameStep::replayed steps alike).
    FrameStep step(show, {}, Playback(plan.timeline.events));
    for (int k = 0; k < plan.count && !stop.requested(); ++k) {
        const double t = replay_time(k, options.fps);  // not accumulated: frame k is exact
        char what[48];
        std::snprintf(what, sizeof what, "t %.2f s", t);
        bar.show(std::size_t(k), what);
        if (auto drawn = render(step.step(show, played, {.time_s = t, .instant = options.instant})); !drawn) {
            bar.clear();
            return write_failed(drawn.error());
        }
        if (auto queued = saver.submit(options.out / frame_name(k), render.target().read_display()); !queued) {
            bar.clear();
            return write_failed(queued.error());
        }
    }
    if (auto done = saver.finish(); !done) {
        bar.clear();
        return write_failed(done.error());
    }
    return saver.saved();
}

// After a whole sequence: the stale frames gone, what was written said, and the video encoded.
int finish_sequence(const ReplayOptions& options, const ReplayPlan& plan, const StopOnSignal& stop) {
    const CueList& list = plan.opened.list;
    remove_stale_frames(options.out, plan.count);
    std::cout << options.out.string() << ": " << plan.count << " frames, 0 to " << decimal(plan.timeline.end_s)
              << " s at " << decimal(options.fps) << " fps, cues " << list.cues[plan.from].number.text() << " to "
              << list.cues[plan.to].number.text() << "\n";
    if (!options.video.empty()) {
        if (auto encoded = encode_video(plan.ffmpeg, options.out, plan.count, options.fps, options.video,
                                        [&] { return stop.requested(); });
            !encoded) {
            std::cerr << "previs: " << encoded.error().message << "\n";
            return stop.requested() ? stop.exit_code() : EXIT_FAILURE;
        }
        std::cout << options.video.string() << "\n";
    }
    return EXIT_SUCCESS;
}

}  // namespace

int run_replay(const ReplayOptions& options) {
    if (options.out.empty()) return replay_in_window(options);
    const auto plan = plan_replay(options);
    if (!plan) return failure(plan.error().message);

    auto headless = start_renderer(plan->opened.show);
    if (!headless) return failure(headless.error().message);
    if (!options.at)
        if (auto made = make_out_folder(options.out); !made) return failure(made.error().message);
    // The timeline ends where cue `to` would follow on; without its follow the last frame (at end_s
    // itself) still shows `to`, not the first instant of the next cue.
    CueList played = plan->opened.list;
    played.cues[plan->to].follow_s.reset();
    ReplayRender render(options, *plan, *headless);
    if (options.at) return render_moment(options, *plan, played, render);

    StopOnSignal stop;
    const auto written = render_sequence(options, *plan, played, render, stop);
    if (!written) return failure(written.error().message);
    if (stop.requested()) {
        std::cerr << "previs: interrupted: " << *written << " of " << plan->count << " frames written to "
                  << options.out.string() << (options.video.empty() ? "" : "; no video") << "\n";
        return stop.exit_code();
    }
    return finish_sequence(options, *plan, stop);
}

}  // namespace previs::app
