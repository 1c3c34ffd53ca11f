// When a document's unsaved changes are due for an autosave, on an injected clock: a fixed delay
// after the first change since the last save or autosave, or at once for a change the designer
// would hate to lose (a cue recorded). Knows nothing of files: its owner writes the autosave.
#pragma once

#include <chrono>

namespace previs {

class AutosaveClock {
public:
    using Clock = std::chrono::steady_clock;
    using Time = Clock::time_point;

    // Typing in a label or a time waits this long, so the autosave is not written every keystroke.
    static constexpr Clock::duration kDelay = std::chrono::seconds(5);

    enum class Urgency { soon, now };

    void changed(Time now, Urgency urgency = Urgency::soon);
    // The autosave is written, or failed (then it is due again kDelay after `now`, not every frame).
    void autosaved();
    void autosave_failed(Time now);
    void saved();

    bool dirty() const { return dirty_; }                   // changes not saved
    bool pending() const { return dirty_ && !autosaved_; }  // changes the autosave lacks
    bool due(Time now) const;

private:
    bool dirty_ = false;
    bool autosaved_ = false;  // the changes since the last save are all in the autosave
    bool urgent_ = false;
    Time since_{};  // the first change the autosave lacks
};

}  // namespace previs
