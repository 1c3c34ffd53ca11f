#include "previs/core/unsaved_changes.hpp"

namespace previs {

void UnsavedChanges::mark_changed(Clock::time_point now, bool urgent) {
    if (!unprotected()) {  // the first change the autosave lacks starts the clock
        since_ = now;
        urgent_ = false;
    }
    urgent_ = urgent_ || urgent;
    dirty_ = true;
    autosaved_ = false;
}

bool UnsavedChanges::autosave_due(Clock::time_point now) const {
    return unprotected() && (urgent_ || now - since_ >= delay_);
}

void UnsavedChanges::autosave_failed(Clock::time_point now) {
    since_ = now;
    urgent_ = false;
}

void UnsavedChanges::saved() {
    dirty_ = false;
    autosaved_ = false;
    urgent_ = false;
}

}  // namespace previs
