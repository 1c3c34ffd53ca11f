// `previs bench --window`: the real window driven through a scripted minute by xdotool (as a user's
// X server sees input, under Xvfb on a machine without a display): orbiting the camera with the
// wheel zooming, cue fades in the show's haze, typing in the command line, and idle. A thread runs
// the script; the window's loop records each frame's time and render scale in the phase then
// running, and counts the input events it hands to ImGui. At the end one line per phase
// (previs::bench::phase_line), then how soon the view was full again after the motion stopped.
#pragma once

#include <atomic>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "previs/bench/window_phases.hpp"
#include "previs/core/result.hpp"

namespace previs::bench {

class WindowBench {
public:
    // Checks for xdotool; the script starts once the window titled `title` shows.
    static Result<std::unique_ptr<WindowBench>> start(const std::string& title);
    ~WindowBench();
    WindowBench(const WindowBench&) = delete;
    WindowBench& operator=(const WindowBench&) = delete;

    // After each frame: its time, the view's render scale, whether it moved and was drawn this
    // frame, the key, button and wheel events handed to ImGui so far, and where the view's centre is (the
    // script drags there).
    void frame(double ms, float scale, bool moving, bool drawn, std::uint64_t seen, glm::vec2 view_centre);
    // The script is over and every phase measured: the window can close.
    bool done() const { return done_; }
    // The report's lines; whether the script ran to its end.
    std::vector<std::string> report() const;
    bool failed() const { return !failure_.empty(); }

private:
    WindowBench() = default;
    void run_script(std::string title);
    // Runs `args` (xdotool's commands); the events it sends are counted into the running phase.
    void xdotool(const std::string& args, std::uint64_t events);
    void wait_for_input();  // until the window has seen what was sent (or a few seconds passed)

    std::vector<WindowPhase> phases_;  // the main thread writes frames; the script sent
    std::atomic<int> phase_{-1};       // the phase running; -1 before the window shows
    std::atomic<std::uint64_t> sent_{0}, seen_{0};
    std::atomic<float> centre_x_{0.0f}, centre_y_{0.0f};
    std::atomic<bool> done_{false};
    std::vector<std::uint64_t> seen_at_start_;  // per phase, seen_ when it began (main thread)
    int last_phase_ = -1;                       // the phase of the last frame (main thread)
    std::optional<double> still_since_s_;       // the clock when the view last moved (main thread)
    double clock_s_ = 0.0;                      // frame times added up (main thread)
    double worst_settle_s_ = 0.0;               // the longest wait for full resolution after motion
    std::string failure_;                       // an xdotool that failed
    std::jthread script_;
};

}  // namespace previs::bench
