// Start-up phases of a headless command, for `previs bench --startup`. When the environment holds
// PREVIS_STARTUP_TRACE, the steady clock's nanoseconds at which the bench started the process, each
// mark prints "start-up: PHASE MS CPU" on stderr: MS the time since that start, so that what comes
// before main (the dynamic loader, static constructors) shows as the first phase, and CPU the
// process's user and system time so far, every thread (on a loaded machine the steadier figure).
// Without the variable a mark costs a getenv and prints nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace previs::bench {

inline constexpr const char* kStartupTraceVariable = "PREVIS_STARTUP_TRACE";

// Prints the mark for `phase` (a few words, no digits at its end) when tracing.
void mark_startup(std::string_view phase);

struct StartupMark {
    std::string phase;
    double ms = 0.0;      // since the process was started
    double cpu_ms = 0.0;  // the process's CPU time by then
};

// This process's user and system time so far, every thread, ms.
double process_cpu_ms();

// A line as mark_startup prints it, or nullopt for any other line.
std::optional<StartupMark> parse_startup_mark(std::string_view line);

}  // namespace previs::bench
