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
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/text.hpp"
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

// A checked headless request: the show and its list, the camera, the cues played and the timeline.
struct ReplayPlan {
    CueShow opened;
    std::size_t camera = 0;
    std::size_t from = 0, to = 0;
    Timeline timeline;
    int count = 0;                 // frames of the sequence (with --at: unused)
    io::FrameRange range;          // the frames this run renders (--frames, --shard; else all)
    std::filesystem::path ffmpeg;  // with --video
};

// What is wrong with the outputs asked for together, before the show is read.
Result<void> check_combination(const ReplayOptions& options) {
    const bool part = !options.frames.empty() || !options.shard.empty();
    if (!options.frames.empty() && !options.shard.empty()) return fail("--frames: not with --shard (one or the other)");
    if (options.at && (part || options.resume)) return fail("--at: not with --frames, --shard or --resume");
    if (part && !options.video.empty())
        return fail(
            "--video: not with --frames or --shard (a part of the frames; once every part is written, "
            "encode them with --merge DIR --video FILE)");
    if (!options.merge.empty()) {
        if (!options.out.empty() || options.at || part || options.resume)
            return fail("--merge: not with --out, --at, --frames, --shard or --resume (it renders nothing)");
        if (options.video.empty()) return fail("--merge: needs --video FILE (what to encode the frames into)");
    }
    return {};
}

// What is wrong with --at, --video and their ffmpeg, before the show is read; the ffmpeg to run.
Result<std::filesystem::path> check_outputs(const ReplayOptions& options) {
    if (auto combined = check_combination(options); !combined) return std::unexpected(combined.error());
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
    const int count = int(last) + 1;
    auto range = !options.frames.empty()  ? io::frame_range(options.frames, count)
                 : !options.shard.empty() ? io::shard_range(options.shard, count)
                                          : Result<io::FrameRange>(io::FrameRange{0, count});
    if (!range) return fail((options.frames.empty() ? "--shard: " : "--frames: ") + range.error().message);
    return ReplayPlan{std::move(*opened), *camera, *from, *to, std::move(timeline), count, *range, std::move(*ffmpeg)};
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

// What a run renders, as its last line and --check say it: "DIR: 77 frames, 0 to 7.6 s at 10
// fps, cues 1 to 3", or for a part "DIR: frames 20-39 of 77, 2 to 3.9 s at 10 fps, cues 1 to 3".
std::string describe_run(const std::filesystem::path& dir, const ReplayOptions& options, const ReplayPlan& plan) {
    const CueList& list = plan.opened.list;
    const io::FrameRange& r = plan.range;
    const std::string cues = " at " + decimal(options.fps) + " fps, cues " + list.cues[plan.from].number.text() +
                             " to " + list.cues[plan.to].number.text();
    if (r == io::FrameRange{0, plan.count})
        return dir.string() + ": " + std::to_string(plan.count) + " frames, 0 to " + decimal(plan.timeline.end_s) +
               " s" + cues;
    if (r.size() == 0) return dir.string() + ": no frames of " + std::to_string(plan.count) + " (an empty shard)";
    return dir.string() + ": frames " + std::to_string(r.first) + "-" + std::to_string(r.end - 1) + " of " +
           std::to_string(plan.count) + ", " + decimal(replay_time(r.first, options.fps)) + " to " +
           decimal(replay_time(r.end - 1, options.fps)) + " s" + cues;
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
    const auto missing = io::missing_frames(options.merge, plan.count);
    if (!missing) return failure("--merge: " + missing.error().message);
    if (!missing->empty()) {
        std::vector<int> numbers(missing->begin(), missing->end());
        return failure("--merge: " + options.merge.string() + " lacks " + std::to_string(missing->size()) + " of the " +
                       std::to_string(plan.count) + " frames: " +
                       excerpt(format_fixture_numbers(numbers), kQuotedBytes) + " (render them, e.g. with --resume)");
    }
    StopOnSignal stop;
    return encode(options, plan, options.merge, stop);
}

// After a sequence: the stale frames gone (a whole run's), what was written said, the video encoded.
int finish_sequence(const ReplayOptions& options, const ReplayPlan& plan, const StopOnSignal& stop) {
    if (plan.range == io::FrameRange{0, plan.count}) remove_stale_frames(options.out, plan.count);
    std::cout << describe_run(options.out, options, plan) << "\n";
    return options.video.empty() ? EXIT_SUCCESS : encode(options, plan, options.out, stop);
}

// --check: what the run would do, said and nothing done.
int check_only(const ReplayOptions& options, const ReplayPlan& plan) {
    const std::string what = options.at ? options.out.string() + ": one image at " + decimal(*options.at) + " s"
                             : !options.merge.empty()
                                 ? "merge " + std::to_string(plan.count) + " frames of " + options.merge.string()
                                 : describe_run(options.out, options, plan) + (options.resume ? ", resumed" : "");
    std::cout << "check: " << what << (options.video.empty() ? "" : "; video " + options.video.string()) << "\n";
    return EXIT_SUCCESS;
}

}  // namespace

int run_replay(const ReplayOptions& options) {
    if (options.out.empty() && options.merge.empty()) return replay_in_window(options);
    const auto plan = plan_replay(options);
    if (!plan) return failure(plan.error().message);
    if (options.merge.empty()) print_import_losses(plan->opened.show, options.verbose);
    if (options.check) return check_only(options, *plan);
    if (!options.merge.empty()) return merge_frames(options, *plan);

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
        std::cerr << "previs: interrupted: " << *written << " of " << plan->range.size() << " frames written to "
                  << options.out.string() << (options.video.empty() ? "" : "; no video") << "\n";
        return stop.exit_code();
    }
    return finish_sequence(options, *plan, stop);
}

}  // namespace previs::app
