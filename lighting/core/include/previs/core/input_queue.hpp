// The window's keys, characters, mouse buttons and wheel steps, queued as they arrive and handed
// out a frame at a time, so that no input is lost at any frame rate. Dear ImGui 1.86 (Debian 12's)
// reads key and button *states* once a frame: a press and its release between two frames were
// never seen. As ImGui 1.87's input queue ("trickling"), a frame takes the events in order and
// stops before one that the frame could not show in its order, which waits for the next frame:
//   - a key or button changing a second time (its down and up then land in two frames);
//   - a character after an editing key changed (1.86's text field reads the frame's characters
//     before its keys, so Backspace then "y" would delete the "y"), or after a click or a wheel
//     step (the click may move the focus first);
//   - a key after a click; a click after a wheel step; a wheel step after a click;
//   - a modifier (shift, ctrl, alt, super) changing after another key changed (xdotool's ctrl+L
//     is ctrl down, L down, L up, ctrl up: with L down and ctrl up in one frame, ImGui saw an L
//     without ctrl).
// Codes are GLFW's (the queue needs no GLFW): keys below kFirstEditingKey are printable, those
// from it on (Escape, Enter, Tab, Backspace, the arrows, the modifiers...) edit text or move.
#pragma once

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <glm/glm.hpp>
#include <string>

namespace previs {

inline constexpr int kInputKeys = 512;         // as ImGui 1.86's io.KeysDown
inline constexpr int kInputButtons = 5;        // as ImGui's io.MouseDown
inline constexpr int kFirstEditingKey = 256;   // GLFW_KEY_ESCAPE
inline constexpr int kFirstModifierKey = 340;  // GLFW_KEY_LEFT_SHIFT
inline constexpr int kLastModifierKey = 347;   // GLFW_KEY_RIGHT_SUPER

struct InputEvent {
    enum class Kind : std::uint8_t { key, button, text, scroll };
    Kind kind = Kind::key;
    int code = 0;            // key: 0..kInputKeys-1; button: 0..kInputButtons-1
    bool down = false;       // key and button: pressed (true) or released
    char32_t character = 0;  // text
    glm::vec2 scroll{0.0f};  // scroll: wheel steps, x right and y up

    static InputEvent key(int code, bool down) { return {.kind = Kind::key, .code = code, .down = down}; }
    static InputEvent button(int code, bool down) { return {.kind = Kind::button, .code = code, .down = down}; }
    static InputEvent text(char32_t c) { return {.kind = Kind::text, .character = c}; }
    static InputEvent wheel(glm::vec2 steps) { return {.kind = Kind::scroll, .scroll = steps}; }
};

// What one frame sees: the keys and buttons down once its events are in, the characters typed and
// the wheel steps, in the order they came.
struct InputFrame {
    std::bitset<kInputKeys> keys;
    std::array<bool, kInputButtons> buttons{};
    std::u32string text;
    glm::vec2 wheel{0.0f};
    std::size_t events = 0;  // taken from the queue this frame
};

class InputQueue {
public:
    // An event as it arrives; a key or button code out of range is dropped (counted as refused).
    void push(const InputEvent& event);
    // This frame's events, taken from the queue by the rules above; call once a frame.
    InputFrame next_frame();
    // A frame that takes nothing: the keys and buttons as they are, the events kept for later
    // (while the keyboard focus moves to a field, so that what is typed next reaches it).
    InputFrame unchanged() const;

    std::size_t pending() const { return queue_.size(); }
    std::uint64_t received() const { return received_; }    // pushed and kept
    std::uint64_t delivered() const { return delivered_; }  // handed to a frame
    std::uint64_t refused() const { return refused_; }

private:
    std::deque<InputEvent> queue_;
    std::bitset<kInputKeys> keys_;
    std::array<bool, kInputButtons> buttons_{};
    std::uint64_t received_ = 0, delivered_ = 0, refused_ = 0;
};

}  // namespace previs
