#include "previs/io/replay_plan.hpp"

#include <cmath>
#include <string>

#include "previs/core/fixture_numbers.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/text.hpp"
#include "previs/io/image_file.hpp"

namespace previs::io {

namespace {

// What is wrong with the outputs asked for together, before the show is read.
Result<void> check_combination(const ReplayRequest& options) {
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
Result<std::filesystem::path> check_outputs(const ReplayRequest& options) {
    if (auto combined = check_combination(options); !combined) return std::unexpected(combined.error());
    if (options.at && !options.video.empty()) return fail("--video: not with --at (--at renders one image)");
    if (options.at)
        if (const auto e = encoding_for(options.out); !e) return fail("--out: " + e.error().message);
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

}  // namespace

Result<ReplayPlan> plan_replay(const ReplayRequest& options) {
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
    auto range = !options.frames.empty()  ? frame_range(options.frames, count)
                 : !options.shard.empty() ? shard_range(options.shard, count)
                                          : Result<FrameRange>(FrameRange{0, count});
    if (!range) return fail((options.frames.empty() ? "--shard: " : "--frames: ") + range.error().message);
    return ReplayPlan{std::move(*opened), *camera, *from, *to, std::move(timeline), count, *range, std::move(*ffmpeg)};
}

std::string describe_run(const std::filesystem::path& dir, const ReplayRequest& options, const ReplayPlan& plan) {
    const CueList& list = plan.opened.list;
    const FrameRange& r = plan.range;
    const std::string cues = " at " + decimal(options.fps) + " fps, cues " + list.cues[plan.from].number.text() +
                             " to " + list.cues[plan.to].number.text();
    if (r == FrameRange{0, plan.count})
        return dir.string() + ": " + std::to_string(plan.count) + " frames, 0 to " + decimal(plan.timeline.end_s) +
               " s" + cues;
    if (r.size() == 0) return dir.string() + ": no frames of " + std::to_string(plan.count) + " (an empty shard)";
    return dir.string() + ": frames " + std::to_string(r.first) + "-" + std::to_string(r.end - 1) + " of " +
           std::to_string(plan.count) + ", " + decimal(replay_time(r.first, options.fps)) + " to " +
           decimal(replay_time(r.end - 1, options.fps)) + " s" + cues;
}

Result<void> check_merge(const ReplayRequest& options, const ReplayPlan& plan) {
    const auto missing = missing_frames(options.merge, plan.count);
    if (!missing) return fail("--merge: " + missing.error().message);
    if (!missing->empty())
        return fail("--merge: " + options.merge.string() + " lacks " + std::to_string(missing->size()) + " of the " +
                    std::to_string(plan.count) + " frames: " + excerpt(format_fixture_numbers(*missing), kQuotedBytes) +
                    " (render them, e.g. with --resume)");
    return {};
}

std::string describe_check(const ReplayRequest& options, const ReplayPlan& plan) {
    const std::string what = options.at ? options.out.string() + ": one image at " + decimal(*options.at) + " s"
                             : !options.merge.empty()
                                 ? "merge " + std::to_string(plan.count) + " frames of " + options.merge.string()
                                 : describe_run(options.out, options, plan) + (options.resume ? ", resumed" : "");
    return "check: " + what + (options.video.empty() ? "" : "; video " + options.video.string());
}

}  // namespace previs::io
