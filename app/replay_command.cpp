// `previs replay`: the cue list played in the window in real time, or headless as an image sequence
// (frame k at t = k / fps of replay_timeline, exact and repeatable), one moment of it, or a video.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "failure.hpp"
#include "commands.hpp"
#include "cue_render.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/io/replay_plan.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

using io::describe_run, io::encode_video, io::frame_name, io::make_out_folder, io::plan_replay, io::remove_stale_frames,
    io::ReplayPlan;

namespace {

// Without --out: the window, GO pressed at start. Its options apply only headless.
int replay_in_window(const ReplayOptions& options) {
    const std::pair<const char*, bool> headless_only[] = {
        {"--from", !options.from.empty()},   {"--to", !options.to.empty()},    {"--camera", !options.camera.empty()},
        {"--video", !options.video.empty()}, {"--at", options.at.has_value()}, {"--frames", !options.frames.empty()},
        {"--shard", !options.shard.empty()}, {"--resume", options.resume},     {"--check", options.check}};
    for (const auto& [name, given] : headless_only)
        if (given) return failure(std::string(name) + ": only with --out (the window plays the whole list live)");
    if (options.haze) return failure("--haze: only with --out (in the window the Stage panel sets the haze)");
    // The list checked here, so that a missing or bad cue file is the same one line as headless.
    auto opened = open_cue_show(options.show, options.cues, "--cues");
    if (!opened) return failure(opened.error().message);
    print_import_losses(opened->show, options.verbose);
    WindowOptions window;
    window.show = options.show;
    window.cues = options.cues;
    window.network = options.network;
    window.go = true;
    window.ev = options.ev;
    return run_window(window);
}

// Renders a frame of the plan's show from its camera into the target.
class ReplayRender {
public:
    ReplayRender(const ReplayOptions& options, const ReplayPlan& plan, HeadlessRenderer& headless)
        : show_(plan.opened.show),
          view_(show_.camera(plan.camera)),
          haze_(options.haze),
          headless_(headless),
          target_(options.size),
          settings_{.size = options.size, .look = options.look, .samples = options.samples} {}

    // The frame at `show_clock_s`: the time (in ms) seeds the air's sampling, so frames differ and
    // the same moment is the same in a whole run, a shard, a run from a later cue and --at.
    Result<void> operator()(const Frame& frame, double show_clock_s) {
        settings_.atmosphere = drawn_atmosphere(frame.atmosphere, haze_);
        settings_.noise_seed = std::uint32_t(std::llround(show_clock_s * 1000.0));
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
                                            : FrameStep::replayed(show, played, plan.timeline, t, options.fps),
                            plan.timeline.clock_s + t);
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
    ProgressBar bar("replay", std::size_t(plan.range.size()));
    // The heads move from frame to frame as in the window (FrameStep::replayed steps alike); the
    // frames before the range and those already written are stepped, not drawn, so that every
    // frame is the one a whole run has, byte for byte.
    FrameStep step = FrameStep::replaying(show, played, plan.timeline);
    for (int k = 0; k < plan.range.end && !stop.requested(); ++k) {
        const double t = replay_time(k, options.fps);  // not accumulated: frame k is exact
        const FrameInput in{.time_s = t, .instant = options.instant};
        if (k < plan.range.first || (options.resume && io::frame_written(options.out, k))) {
            step.advance(show, played, in);
            continue;
        }
        char what[48];
        std::snprintf(what, sizeof what, "t %.2f s", t);
        bar.show(std::size_t(k - plan.range.first), what);
        if (auto drawn = render(step.step(show, played, in), plan.timeline.clock_s + t); !drawn) {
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

// Encodes the sequence's frames in `dir` into --video.
int encode(const ReplayOptions& options, const ReplayPlan& plan, const std::filesystem::path& dir,
           const StopOnSignal& stop) {
    if (auto encoded =
            encode_video(plan.ffmpeg, dir, plan.count, options.fps, options.video, [&] { return stop.requested(); });
        !encoded) {
        std::cerr << "previs: " << encoded.error().message << "\n";
        return stop.requested() ? stop.exit_code() : EXIT_FAILURE;
    }
    std::cout << options.video.string() << "\n";
    return EXIT_SUCCESS;
}

// --merge DIR: every frame of the sequence there, encoded; nothing rendered.
int merge_frames(const ReplayOptions& options, const ReplayPlan& plan) {
    if (auto complete = io::check_merge(options, plan); !complete) return failure(complete.error().message);
    StopOnSignal stop;
    return encode(options, plan, options.merge, stop);
}

// After a sequence: the stale frames gone (a whole run's), what was written said, the video encoded.
int finish_sequence(const ReplayOptions& options, const ReplayPlan& plan, const StopOnSignal& stop) {
    if (plan.range == io::FrameRange{0, plan.count}) remove_stale_frames(options.out, plan.count);
    std::cout << describe_run(options.out, options, plan) << "\n";
    return options.video.empty() ? EXIT_SUCCESS : encode(options, plan, options.out, stop);
}

}  // namespace

int run_replay(const ReplayOptions& options) {
    if (options.out.empty() && options.merge.empty()) return replay_in_window(options);
    if (options.check || !options.merge.empty()) {  // nothing rendered
        const auto plan = plan_replay(options);
        if (!plan) return failure(plan.error().message);
        if (options.merge.empty()) print_import_losses(plan->opened.show, options.verbose);
        if (!options.check) return merge_frames(options, *plan);
        std::cout << io::describe_check(options, *plan) << "\n";
        return EXIT_SUCCESS;
    }

    auto started = gl::start_renderer_while([&] { return plan_replay(options); });
    const auto& plan = started.first;
    if (!plan) return failure(plan.error().message);
    print_import_losses(plan->opened.show, options.verbose);
    auto& headless = started.second;
    if (!headless) return failure(headless.error().message);
    headless->renderer.load(plan->opened.show);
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
        std::cerr << "previs: interrupted: " << *written << " of " << plan->range.size() << " frames written to "
                  << options.out.string() << (options.video.empty() ? "" : "; no video") << "\n";
        return stop.exit_code();
    }
    return finish_sequence(options, *plan, stop);
}

}  // namespace previs::app
