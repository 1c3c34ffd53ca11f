#include "previs/bench/window_bench.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace previs::bench {

namespace {

using namespace std::chrono_literals;

constexpr const char* kPhases[] = {"orbit", "fade", "typing", "idle"};
constexpr int kPhaseCount = 4;

// `text` as one shell word.
std::string shell_word(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

Result<std::unique_ptr<WindowBench>> WindowBench::start(const std::string& title) {
    if (std::system("command -v xdotool >/dev/null 2>&1") != 0)
        return fail("bench --window: xdotool not found (Debian's xdotool; setup.sh installs it)");
    std::unique_ptr<WindowBench> bench(new WindowBench());
    for (const char* name : kPhases) bench->phases_.push_back({.name = name});
    bench->seen_at_start_.assign(kPhaseCount + 1, 0);
    bench->script_ = std::jthread([b = bench.get(), title] { b->run_script(title); });
    return bench;
}

WindowBench::~WindowBench() = default;  // the jthread joins

void WindowBench::xdotool(const std::string& args, std::uint64_t events) {
    if (!failure_.empty()) return;
    sent_ += events;
    phases_[std::size_t(phase_.load())].sent += events;
    if (std::system(("xdotool " + args + " >/dev/null").c_str()) != 0) failure_ = "xdotool " + args + " failed";
}

void WindowBench::wait_for_input() {
    const auto until = std::chrono::steady_clock::now() + 5s;
    while (seen_ < sent_ && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(10ms);
}

void WindowBench::run_script(std::string title) {
    // The window shows and takes the keyboard; its first frames place the view.
    if (std::system(("xdotool search --sync --onlyvisible --name " + shell_word("^" + title + "$") +
                     " windowfocus --sync >/dev/null")
                        .c_str()) != 0)
        failure_ = "xdotool cannot find the window " + title;
    while (failure_.empty() && centre_x_ == 0.0f) std::this_thread::sleep_for(10ms);
    std::this_thread::sleep_for(1s);  // the first frames, slower than the rest, are not a phase's

    // Orbit: a left drag across the view for 12 s, the wheel zooming in and out on the way.
    phase_ = 0;
    const int x = int(centre_x_), y = int(centre_y_);
    xdotool("mousemove " + std::to_string(x) + " " + std::to_string(y) + " mousedown 1", 1);
    for (int step = 0; step < 24; ++step) {
        std::string moves;
        for (int k = 0; k < 20; ++k)
            moves += "mousemove_relative -- " + std::string(step % 12 < 6 ? "6" : "-6") + " 0 sleep 0.025 ";
        xdotool(moves + (step % 4 == 1 ? "click 4" : step % 4 == 3 ? "click 5" : ""), step % 2 == 1 ? 1 : 0);
    }
    xdotool("mouseup 1", 1);
    wait_for_input();
    std::this_thread::sleep_for(1s);  // the view settles to full resolution within the phase

    // Fade: GO (cue 1's fade in the show's haze), GO again (cue 2, its gobos shaking), BACK.
    phase_ = 1;
    for (const char* key : {"space", "space", "BackSpace"}) {
        xdotool(std::string("key --delay 0 ") + key, 2);
        std::this_thread::sleep_for(5s);
    }
    wait_for_input();

    // Typing: ctrl+L, then lines at about 12 characters a second, each press shorter than a frame.
    phase_ = 2;
    xdotool("key --delay 0 ctrl+l", 4);
    for (int round = 0; round < 3; ++round)
        for (const std::string line : {"select 101-104", "select 201"}) {
            xdotool("type --delay 80 " + shell_word(line), 2 * line.size());
            xdotool("key --delay 0 Return", 2);
        }
    xdotool("key --delay 0 Escape", 2);
    wait_for_input();

    // Idle: nothing moves, nothing is typed.
    phase_ = 3;
    std::this_thread::sleep_for(8s);
    phase_ = kPhaseCount;
    done_ = true;
}

void WindowBench::frame(double ms, float scale, bool moving, bool drawn, std::uint64_t seen, glm::vec2 view_centre) {
    centre_x_ = view_centre.x;
    centre_y_ = view_centre.y;
    seen_ = seen;
    clock_s_ += ms / 1000.0;
    const int phase = phase_;
    for (int p = last_phase_ + 1; p <= phase && p <= kPhaseCount; ++p)
        if (p >= 0) seen_at_start_[std::size_t(p)] = seen;
    last_phase_ = std::max(last_phase_, phase);
    if (moving && scale < 1.0f) still_since_s_ = clock_s_;
    if (!moving && drawn && scale == 1.0f && still_since_s_) {
        worst_settle_s_ = std::max(worst_settle_s_, clock_s_ - *still_since_s_);
        still_since_s_.reset();
    }
    if (phase < 0 || phase >= kPhaseCount) return;
    phases_[std::size_t(phase)].frame_ms.push_back(ms);
    phases_[std::size_t(phase)].scales.push_back(scale);
}

std::vector<std::string> WindowBench::report() const {
    std::vector<std::string> lines;
    for (int p = 0; p < kPhaseCount; ++p) {
        WindowPhase phase = phases_[std::size_t(p)];
        phase.seen = seen_at_start_[std::size_t(p) + 1] - seen_at_start_[std::size_t(p)];
        lines.push_back(phase_line(phase));
    }
    // The p95 goal is 60 ms a frame.
    for (int p = 0; p < kPhaseCount; ++p) lines.push_back(phase_detail(phases_[std::size_t(p)], 60.0));
    char settle[96];
    std::snprintf(settle, sizeof settle, "full resolution %.2f s after the motion stopped (the longest wait)",
                  worst_settle_s_);
    lines.emplace_back(settle);
    if (!failure_.empty()) lines.push_back("failed: " + failure_);
    return lines;
}

}  // namespace previs::bench
