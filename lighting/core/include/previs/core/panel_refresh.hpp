// How often the window paints its panels while only their live figures change. In a fade the
// cue's progress bar and the fixtures' values change every frame, and painting the panels costs
// about as much as a moving frame's view (bench --window: a fade's median frame 44 -> 37 ms at
// 10 paintings a second). So while the views are drawn every frame and nothing was typed or
// clicked of late, changed panels are painted at most once an `interval`, the change kept until
// then; a change with the views still, or just after input, is painted at once (a key shows in
// the frame it arrives). The clock is injected.
#pragma once

#include <chrono>
#include <optional>

namespace previs {

class PanelRefresh {
public:
    using Clock = std::chrono::steady_clock;
    using Time = Clock::time_point;

    struct Settings {
        Clock::duration interval = std::chrono::milliseconds(100);
        // Input this recent paints at once: what the user does shows in its frame.
        Clock::duration after_input = std::chrono::milliseconds(300);
    };

    PanelRefresh() = default;
    explicit PanelRefresh(Settings settings) : settings_(settings) {}

    // Whether to paint the panels in the frame at `now`: `changed`, they look other than in the
    // last frame; `views_drawn`, the views were drawn in this frame; `last_input`, the last frame
    // with input. A change not painted is kept (stale) until it is.
    bool paint(Time now, bool changed, bool views_drawn, std::optional<Time> last_input);
    // The panels were painted at `now` whatever paint said (the window's canvas was new, or a
    // panel floats over a view, which paints them with it).
    void painted(Time now);
    // Whether a change waits to be painted: the window must not sleep through it.
    bool stale() const { return stale_; }

private:
    Settings settings_;
    bool stale_ = false;
    std::optional<Time> painted_;
};

}  // namespace previs
