#include "previs/core/autosave_clock.hpp"

namespace previs {

void AutosaveClock::changed(Time now, Urgency urgency) {
    if (urgency == Urgency::now) urgent_ = true;
    else if (!pending()) since_ = now;  // the clock starts at the first change the autosave lacks
    dirty_ = true;
    autosaved_ = false;
}

void AutosaveClock::autosaved() {
    autosaved_ = true;
    urgent_ = false;
}

void AutosaveClock::autosave_failed(Time now) {
    since_ = now;
    urgent_ = false;
}

void AutosaveClock::saved() { dirty_ = autosaved_ = urgent_ = false; }

bool AutosaveClock::due(Time now) const { return pending() && (urgent_ || now - since_ >= kDelay); }

}  // namespace previs
