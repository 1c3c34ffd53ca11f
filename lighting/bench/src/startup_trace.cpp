#include "previs/bench/startup_trace.hpp"

#include <sys/resource.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace previs::bench {

namespace {

constexpr std::string_view kPrefix = "start-up: ";

// The start the bench passed, in the steady clock's nanoseconds, or nullopt when not tracing.
std::optional<std::int64_t> traced_start() {
    const char* value = std::getenv(kStartupTraceVariable);
    if (!value) return std::nullopt;
    std::int64_t ns = 0;
    const std::string_view text(value);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), ns);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return ns;
}

double number_of(std::string_view text, bool& ok) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    ok = ok && error == std::errc() && end == text.data() + text.size();
    return value;
}

}  // namespace

double process_cpu_ms() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    const auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
}

void mark_startup(std::string_view phase) {
    static const std::optional<std::int64_t> start = traced_start();
    if (!start) return;
    const auto now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
    std::fprintf(stderr, "%.*s%.*s %.3f %.3f\n", int(kPrefix.size()), kPrefix.data(), int(phase.size()), phase.data(),
                 double(now - *start) * 1e-6, process_cpu_ms());
}

std::optional<StartupMark> parse_startup_mark(std::string_view line) {
    if (!line.starts_with(kPrefix)) return std::nullopt;
    line.remove_prefix(kPrefix.size());
    const std::size_t cpu_at = line.rfind(' ');
    if (cpu_at == std::string_view::npos) return std::nullopt;
    const std::size_t ms_at = line.rfind(' ', cpu_at - 1);
    if (ms_at == std::string_view::npos || ms_at == 0 || cpu_at == 0) return std::nullopt;
    bool ok = true;
    StartupMark mark{std::string(line.substr(0, ms_at)), number_of(line.substr(ms_at + 1, cpu_at - ms_at - 1), ok),
                     number_of(line.substr(cpu_at + 1), ok)};
    if (!ok) return std::nullopt;
    return mark;
}

}  // namespace previs::bench
