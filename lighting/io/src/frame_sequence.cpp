#include "previs/io/frame_sequence.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>
#include <vector>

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
