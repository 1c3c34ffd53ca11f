// What a headless `previs replay` is asked for and the plan checked from it before the first frame
// (nothing of it needs GL): the show and its list, the camera, the cues played, the timeline, the
// frames this run renders (a farm's part: --frames or --shard) and the ffmpeg a --video needs.
// app/replay_command.cpp renders the plan; every refusal here is one line naming the option.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "previs/core/result.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/io/frame_sequence.hpp"

namespace previs::io {

struct ReplayRequest {
    std::filesystem::path show;
    std::filesystem::path cues;  // the cue file; empty: the show's own
    std::filesystem::path out;   // a folder for frame-NNNNN.png; with --at, one image file
    double fps = 30.0;
    std::string from, to;         // cue numbers; empty: the first, the last
    double hold_s = 2.0;          // how long each cue stays once its fades are complete
    std::string camera;           // empty: the show's first
    std::filesystem::path video;  // FILE.mp4: encode the sequence with ffmpeg
    std::optional<double> at;     // one still of the timeline at this time, into --out FILE
    std::optional<float> ev;      // --ev: the exposure (EV100) instead of the show's
    // A farm's share (deploy/): --frames A-B or --shard K/N of the sequence (empty: all of it),
    // --resume past frames already written, --merge DIR to encode a finished folder.
    std::string frames, shard;
    bool resume = false;
    std::filesystem::path merge;
};

struct ReplayPlan {
    CueShow opened;
    std::size_t camera = 0;
    std::size_t from = 0, to = 0;
    Timeline timeline;
    int count = 0;                 // frames of the sequence (with --at: unused)
    FrameRange range;              // the frames this run renders (--frames, --shard; else all)
    std::filesystem::path ffmpeg;  // with --video
};

// Everything that can be wrong with the request, found before the first frame.
Result<ReplayPlan> plan_replay(const ReplayRequest& request);

// What a run renders, as its last line and --check say it: "DIR: 77 frames, 0 to 7.6 s at 10
// fps, cues 1 to 3", or for a part "DIR: frames 20-39 of 77, 2 to 3.9 s at 10 fps, cues 1 to 3".
std::string describe_run(const std::filesystem::path& dir, const ReplayRequest& request, const ReplayPlan& plan);

// --merge DIR: every frame of the sequence there, or "--merge: DIR lacks 3 of the 77 frames: 4,
// 9-10 (render them, e.g. with --resume)".
Result<void> check_merge(const ReplayRequest& request, const ReplayPlan& plan);

// --check's line: what the run would do ("check: ..."), nothing done.
std::string describe_check(const ReplayRequest& request, const ReplayPlan& plan);

}  // namespace previs::io
