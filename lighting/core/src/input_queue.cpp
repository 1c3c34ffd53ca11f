#include "previs/core/input_queue.hpp"

namespace previs {

namespace {

// What changed so far in the frame being filled, for the rules in the header.
struct FrameChanges {
    std::bitset<kInputKeys> keys;
    std::bitset<kInputButtons> buttons;
    bool editing_key = false;
    bool plain_key = false;  // a key other than a modifier
    bool wheeled = false;
};

}  // namespace

void InputQueue::push(const InputEvent& event) {
    const bool ranged = event.kind == InputEvent::Kind::key || event.kind == InputEvent::Kind::button;
    const int limit = event.kind == InputEvent::Kind::key ? kInputKeys : kInputButtons;
    if (ranged && (event.code < 0 || event.code >= limit)) {
        ++refused_;
        return;
    }
    queue_.push_back(event);
    ++received_;
}

InputFrame InputQueue::next_frame() {
    FrameChanges changed;
    InputFrame frame;
    // Whether `e` must wait for the next frame; if not, it is put in.
    const auto take = [&](const InputEvent& e) {
        switch (e.kind) {
            case InputEvent::Kind::key:
                if (keys_[e.code] == e.down) return true;  // no change (a repeat): nothing to order
                {
                    const bool modifier = e.code >= kFirstModifierKey && e.code <= kLastModifierKey;
                    if (changed.keys[e.code] || changed.buttons.any() || (modifier && changed.plain_key)) return false;
                    changed.keys[e.code] = true;
                    changed.editing_key |= e.code >= kFirstEditingKey;
                    changed.plain_key |= !modifier;
                    keys_[e.code] = e.down;
                    return true;
                }
            case InputEvent::Kind::button:
                if (buttons_[e.code] == e.down) return true;
                if (changed.buttons[e.code] || changed.wheeled) return false;
                changed.buttons[e.code] = true;
                buttons_[e.code] = e.down;
                return true;
            case InputEvent::Kind::text:
                if (changed.editing_key || changed.buttons.any() || changed.wheeled) return false;
                frame.text += e.character;
                return true;
            case InputEvent::Kind::scroll:
                if (changed.buttons.any()) return false;
                frame.wheel += e.scroll;
                changed.wheeled = true;
                return true;
        }
        return true;
    };
    while (!queue_.empty() && take(queue_.front())) {
        queue_.pop_front();
        ++frame.events;
        ++delivered_;
    }
    frame.keys = keys_;
    frame.buttons = buttons_;
    return frame;
}

InputFrame InputQueue::unchanged() const {
    InputFrame frame;
    frame.keys = keys_;
    frame.buttons = buttons_;
    return frame;
}

}  // namespace previs
