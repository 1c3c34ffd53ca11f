// The unsaved changes of a file the window edits (the show, the cue list) and when its autosave
// is due: `delay` after the first change since the last save or autosave, so that typing in a
// field is not written at every key, or at once after a change marked urgent (a cue recorded: a
// crash a moment later must lose none of it). Time is given, so tests jump it.
#pragma once

#include <chrono>

namespace previs {

class UnsavedChanges {
public:
    using Clock = std::chrono::steady_clock;

    explicit UnsavedChanges(Clock::duration delay) : delay_(delay) {}

    void mark_changed(Clock::time_point now, bool urgent = false);
    bool dirty() const { return dirty_; }  // changes the file lacks
    // Changes the autosave lacks too: what to write when the window closes.
    bool unprotected() const { return dirty_ && !autosaved_; }
    bool autosave_due(Clock::time_point now) const;

    void autosaved() { autosaved_ = true; }  // the autosave holds every change
    void autosave_failed(Clock::time_point now);  // due again `delay` later, not every frame
    void saved();  // the file holds every change

private:
    Clock::duration delay_;
    Clock::time_point since_{};  // the first change the autosave lacks
    bool urgent_ = false;
    bool dirty_ = false;
    bool autosaved_ = false;
};

}  // namespace previs
