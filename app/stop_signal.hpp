// Stopping cleanly on Ctrl-C: the long-running commands (stills, replay, serve, the console's
// chases) finish what they are doing and keep what they have written.
#pragma once

#include <signal.h>

namespace previs::app {

// While one lives, SIGINT and SIGTERM only raise a flag, so that a long render stops after the
// image it is on and keeps what it has written. The previous handlers come back on destruction.
class StopOnSignal {
public:
    StopOnSignal();
    ~StopOnSignal();
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;

    bool requested() const { return signal() != 0; }
    int signal() const;
    // The exit status a shell gives a process the signal killed: 128 + the signal.
    int exit_code() const { return 128 + signal(); }

private:
    struct sigaction old_int_ {
    }, old_term_{};
};

}  // namespace previs::app
