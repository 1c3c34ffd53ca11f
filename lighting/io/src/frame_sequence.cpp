#include "previs/io/frame_sequence.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <optional>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>
#include <vector>

#include "input.hpp"
#include "previs/core/text.hpp"
#include "previs/io/atomic_file.hpp"

extern char** environ;

namespace previs::io {

std::string frame_name(int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", k);
    return name;
}

std::string decimal(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v);
    return text;
}

std::filesystem::path find_on_path(const std::string& program) {
    const char* env = std::getenv("PATH");
    const std::string path = env ? env : "/usr/local/bin:/usr/bin:/bin";
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t end = std::min(path.find(':', start), path.size());
        const std::filesystem::path dir = end == start ? "." : path.substr(start, end - start);  // "" = here
        const std::filesystem::path candidate = dir / program;
        std::error_code ec;
        if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    return {};
}

Result<void> make_out_folder(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return fail("--out: cannot create the folder " + dir.string() + ": " + ec.message());
    if (!std::filesystem::is_directory(dir, ec)) return fail("--out: " + dir.string() + " is not a folder");
    return {};
}

namespace {

std::optional<int> whole_number(std::string_view text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

struct Shard {
    int k = 0, n = 1;
};

Result<Shard> parse_shard(std::string_view text) {
    const std::size_t slash = text.find('/');
    const auto k = slash == std::string_view::npos ? std::nullopt : whole_number(text.substr(0, slash));
    const auto n = slash == std::string_view::npos ? std::nullopt : whole_number(text.substr(slash + 1));
    if (!k || !n) return fail("expected K/N such as 0/4 (the K-th of N, from 0), got " + in_quotes(text));
    if (*n < 1 || *n > kMaxFrames) return fail(in_quotes(text) + ": N is not 1.." + std::to_string(kMaxFrames));
    if (*k < 0 || *k >= *n) return fail(in_quotes(text) + ": K is not 0.." + std::to_string(*n - 1) + " (from 0)");
    return Shard{*k, *n};
}

}  // namespace

Result<FrameRange> frame_range(std::string_view frames, int count) {
    const std::size_t dash = frames.find('-');
    const auto a = dash == std::string_view::npos ? std::nullopt : whole_number(frames.substr(0, dash));
    const auto b = dash == std::string_view::npos ? std::nullopt : whole_number(frames.substr(dash + 1));
    if (!a || !b) return fail("expected A-B such as 0-99 (frame numbers, from 0), got " + in_quotes(frames));
    if (*a > *b) return fail(in_quotes(frames) + " runs backwards");
    if (*a < 0 || *b >= count)
        return fail(in_quotes(frames) + " is outside the sequence's frames 0-" + std::to_string(count - 1));
    return FrameRange{*a, *b + 1};
}

Result<void> check_shard(std::string_view shard) {
    if (auto parsed = parse_shard(shard); !parsed) return std::unexpected(parsed.error());
    return {};
}

Result<FrameRange> shard_range(std::string_view shard, int count) {
    PREVIS_TRY(s, parse_shard(shard));
    // Chunk K is [K * count / N, (K + 1) * count / N): contiguous, covering every frame once, sizes
    // differing by one at most. 64 bits: count * N reaches 10^10.
    const auto bound = [&](long long k) { return int(k * count / s.n); };
    return FrameRange{bound(s.k), bound(s.k + 1)};
}

bool frame_written(const std::filesystem::path& dir, int k) {
    std::error_code ec;
    return std::filesystem::is_regular_file(dir / frame_name(k), ec) &&
           std::filesystem::file_size(dir / frame_name(k), ec) > 0;
}

Result<std::vector<int>> missing_frames(const std::filesystem::path& dir, int count) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return fail(path_text(dir) + " is not a folder");
    std::vector<int> missing;
    for (int k = 0; k < count; ++k)
        if (!frame_written(dir, k)) missing.push_back(k);
    return missing;
}

void remove_stale_frames(const std::filesystem::path& dir, int count) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() != 15 || !name.starts_with("frame-") || !name.ends_with(".png")) continue;
        const std::string digits = name.substr(6, 5);
        if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
        if (std::stoi(digits) >= count) std::filesystem::remove(entry.path(), ec);
    }
}

Result<void> encode_video(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames, int count,
                          double fps, const std::filesystem::path& video, const std::function<bool()>& stop_requested) {
    // Created here, exclusively; ffmpeg (-y) then writes into the file it finds.
    auto temporary_file = io::TemporaryFile::create(video, "cannot write video");
    if (!temporary_file) return fail("--video: " + temporary_file.error().message);
    const std::filesystem::path temporary = temporary_file->path();
    std::vector<std::string> args = {ffmpeg.string(), "-nostdin", "-loglevel", "error", "-y", "-framerate",
                                     decimal(fps), "-i", (frames / "frame-%05d.png").string(), "-frames:v",
                                     std::to_string(count),
                                     // H.264 in 4:2:0 needs even sides; an odd --size gets a black row or column.
                                     "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", "-c:v", "libx264",
                                     temporary.string()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (const int error = posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ); error != 0)
        return fail("--video: cannot run " + ffmpeg.string() + ": " + std::generic_category().message(error));
    // Polled rather than waited on, so that a stop request is seen.
    int status = 0;
    bool passed_on = false;
    while (true) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid || (done == -1 && errno != EINTR)) break;
        if (stop_requested() && !passed_on) {
            kill(pid, SIGTERM);
            passed_on = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (stop_requested()) return fail("--video: interrupted; " + video.string() + " was not written");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                  : "killed by signal " + std::to_string(WTERMSIG(status));
        return fail("--video: ffmpeg failed (" + how + ") encoding " + video.string());
    }
    return temporary_file->commit();
}

}  // namespace previs::io
