#include "stop_signal.hpp"

#include <csignal>

namespace previs::app {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void raise_stop_flag(int signal) { g_stop_signal = signal; }

}  // namespace

StopOnSignal::StopOnSignal() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = raise_stop_flag;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: the renderer's and the image writer's system calls carry on; the flag is looked at
    // between images.
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
}

StopOnSignal::~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
}

int StopOnSignal::signal() const { return g_stop_signal; }

}  // namespace previs::app
