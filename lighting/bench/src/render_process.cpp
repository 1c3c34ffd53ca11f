#include "render_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <string>
#include <system_error>

extern char** environ;

namespace previs::bench {

namespace {

double ms_of(const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; }

// The lines of everything readable from `fd` until its end.
std::vector<std::string> read_lines(int fd) {
    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        text.append(buffer, std::size_t(n));
    }
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
        start = end == std::string::npos ? text.size() : end + 1;
    }
    return lines;
}

}  // namespace

Result<RenderProcess> run_render_process(const std::filesystem::path& show, glm::ivec2 size, std::optional<float> haze,
                                         int samples, const std::filesystem::path& out, bool traced) {
    std::vector<std::string> args = {"previs",
                                     "render",
                                     show.string(),
                                     "--out",
                                     out.string(),
                                     "--size",
                                     std::to_string(size.x) + "x" + std::to_string(size.y)};
    if (haze) {
        char percent[32];
        std::snprintf(percent, sizeof percent, "%.9g", double(*haze));  // reads back as the same float
        args.insert(args.end(), {"--haze", percent});
    }
    if (samples > 1) args.insert(args.end(), {"--samples", std::to_string(samples)});
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // The environment as it is, with the trace's start added when asked (set just before the spawn).
    std::vector<std::string> variables;
    for (char** e = environ; *e; ++e)
        if (!std::string_view(*e).starts_with(std::string(kStartupTraceVariable) + "=")) variables.emplace_back(*e);
    const std::size_t trace_slot = variables.size();
    if (traced) variables.emplace_back();

    int pipe_fds[2] = {-1, -1};
    if (traced && ::pipe2(pipe_fds, O_CLOEXEC) != 0)
        return fail("cannot run previs render: pipe: " + std::generic_category().message(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    if (traced) posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDERR_FILENO);

    const auto start = std::chrono::steady_clock::now();
    if (traced)
        variables[trace_slot] =
            std::string(kStartupTraceVariable) + "=" +
            std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
    std::vector<char*> envp;
    for (std::string& v : variables) envp.push_back(v.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (traced) ::close(pipe_fds[1]);
    if (error != 0) {
        if (traced) ::close(pipe_fds[0]);
        return fail("cannot run previs render: " + std::generic_category().message(error));
    }
    RenderProcess process;
    std::vector<std::string> lines;
    if (traced) {
        lines = read_lines(pipe_fds[0]);
        ::close(pipe_fds[0]);
    }
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    process.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    process.cpu_ms = ms_of(usage.ru_utime) + ms_of(usage.ru_stime);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string why;
        for (const std::string& line : lines)
            if (!parse_startup_mark(line)) why += (why.empty() ? ": " : "; ") + line;
        return fail("previs render failed" + why);
    }
    for (const std::string& line : lines)
        if (auto mark = parse_startup_mark(line)) process.marks.push_back(std::move(*mark));
    return process;
}

}  // namespace previs::bench
