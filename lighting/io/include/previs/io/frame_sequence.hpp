// The files the headless commands write into their --out folder: the folder itself, a replay's
// frame-NNNNN.png sequence (its names, the stale tail of a longer earlier run) and the video ffmpeg
// encodes from it, written atomically like every other file previs writes.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::io {

// frame-%05d.png, the pattern ffmpeg reads back.
inline constexpr int kMaxFrames = 100000;
std::string frame_name(int k);

// The frames [first, end) of a sequence of `count` a run renders: all of them, `--frames A-B`
// (inclusive, as a person counts them) or `--shard K/N`, the K-th (0-based, as Kubernetes' job
// index and a Slurm array from 0 give it) of N contiguous chunks, sized alike to a frame. A shard
// may be empty where N passes the frame count.
struct FrameRange {
    int first = 0;
    int end = 0;

    int size() const { return end - first; }
    bool operator==(const FrameRange&) const = default;
};
Result<FrameRange> frame_range(std::string_view frames, int count);  // "A-B"
Result<FrameRange> shard_range(std::string_view shard, int count);   // "K/N"
// What is wrong with "K/N" before anything is read: K in 0..N-1, N in 1..kMaxFrames.
Result<void> check_shard(std::string_view shard);

// Whether frame k is already in `dir`, written whole: every file previs writes is renamed into
// place once complete, so one that is there is whole (--resume).
bool frame_written(const std::filesystem::path& dir, int k);

// The frames of [0, count) that `dir` lacks, or why it cannot be read: what --merge checks.
Result<std::vector<int>> missing_frames(const std::filesystem::path& dir, int count);

// A number as a person writes it: 10, 29.97, 2.5.
std::string decimal(double v);

// The --out folder, made if missing; "--out: DIR is not a folder" where something else is there.
Result<void> make_out_folder(const std::filesystem::path& dir);

// Frames a longer earlier run left past this one's `count`: without this the folder (and ffmpeg,
// which reads frame-%05d.png until a number is missing) would show them as the sequence's tail.
void remove_stale_frames(const std::filesystem::path& dir, int count);

// The program as execvp would find it on PATH (unset: the default search path), or empty.
std::filesystem::path find_on_path(const std::string& program);

// ffmpeg run directly (no shell: paths go through untouched) on the first `count` frames of
// `frames` into a temporary beside `video`, renamed over it once ffmpeg has succeeded, so a failed
// or interrupted encode leaves no half file. `stop_requested` is polled: a stop is passed on to
// ffmpeg (a terminal's Ctrl-C reaches it by itself, a SIGTERM sent to previs alone does not).
Result<void> encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames, int count,
                          double fps, const std::filesystem::path& video, const std::function<bool()>& stop_requested);

}  // namespace previs::io
