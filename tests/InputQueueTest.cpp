// The window's input queue: every press and release is seen by some frame, in order, at any frame
// rate (ImGui 1.86 alone lost a press and release that fell between two frames).
#include <gtest/gtest.h>

#include "previs/core/input_queue.hpp"

namespace previs {
namespace {

constexpr int kA = 65, kB = 66, kEnter = 257, kBackspace = 259, kLeftCtrl = 341;  // GLFW's codes

// A quick tap (down and up between two frames): down in one frame, up in the next.
TEST(InputQueue, APressAndReleaseInOneFrameAreSeenInTwo) {
    InputQueue q;
    q.push(InputEvent::key(kEnter, true));
    q.push(InputEvent::key(kEnter, false));
    const InputFrame first = q.next_frame();
    EXPECT_TRUE(first.keys[kEnter]);
    EXPECT_EQ(first.events, 1u);
    const InputFrame second = q.next_frame();
    EXPECT_FALSE(second.keys[kEnter]);
    EXPECT_EQ(second.events, 1u);
    EXPECT_EQ(q.pending(), 0u);
    EXPECT_EQ(q.delivered(), 2u);
}

// Typing "ab" fast: each letter's character lands with its key, one letter a frame (the letter's
// second change waits), and nothing is left over.
TEST(InputQueue, FastTypingGivesEveryCharacterInOrder) {
    InputQueue q;
    for (auto [key, c] : {std::pair{kA, U'a'}, std::pair{kB, U'b'}}) {
        q.push(InputEvent::key(key, true));
        q.push(InputEvent::text(c));
        q.push(InputEvent::key(key, false));
    }
    const InputFrame f1 = q.next_frame();
    EXPECT_EQ(f1.text, U"a");
    EXPECT_TRUE(f1.keys[kA]);
    EXPECT_EQ(f1.events, 2u);
    const InputFrame f2 = q.next_frame();  // a's release, b's press and character
    EXPECT_EQ(f2.text, U"b");
    EXPECT_FALSE(f2.keys[kA]);
    EXPECT_TRUE(f2.keys[kB]);
    EXPECT_EQ(f2.events, 3u);
    const InputFrame f3 = q.next_frame();
    EXPECT_EQ(f3.text, U"");
    EXPECT_FALSE(f3.keys[kB]);
    EXPECT_EQ(f3.events, 1u);
    EXPECT_EQ(q.next_frame().events, 0u);
}

// A character after an editing key waits a frame: 1.86's text field reads the characters before
// the keys, so Backspace then "x" in one frame would delete the "x" instead of what was before it.
TEST(InputQueue, ACharacterAfterAnEditingKeyWaitsAFrame) {
    InputQueue q;
    q.push(InputEvent::key(kBackspace, true));
    q.push(InputEvent::text(U'x'));
    const InputFrame first = q.next_frame();
    EXPECT_TRUE(first.keys[kBackspace]);
    EXPECT_EQ(first.text, U"");
    EXPECT_EQ(q.next_frame().text, U"x");
}

// Characters then Return in one frame stay together: the field reads the text, then the key.
TEST(InputQueue, TextThenReturnIsOneFrame) {
    InputQueue q;
    for (char32_t c : std::u32string(U"go")) q.push(InputEvent::text(c));
    q.push(InputEvent::key(kEnter, true));
    const InputFrame f = q.next_frame();
    EXPECT_EQ(f.text, U"go");
    EXPECT_TRUE(f.keys[kEnter]);
    EXPECT_EQ(f.events, 3u);
}

// A held modifier stays down across frames while a click goes through; the click's key after it
// waits (the click may have moved the focus).
TEST(InputQueue, AClickWithCtrlHeldAndAKeyAfterIt) {
    InputQueue q;
    q.push(InputEvent::key(kLeftCtrl, true));
    q.push(InputEvent::button(0, true));
    q.push(InputEvent::button(0, false));
    q.push(InputEvent::key(kA, true));
    const InputFrame f1 = q.next_frame();
    EXPECT_TRUE(f1.keys[kLeftCtrl]);
    EXPECT_TRUE(f1.buttons[0]);
    EXPECT_EQ(f1.events, 2u);
    const InputFrame f2 = q.next_frame();  // the release; the key waits behind the click
    EXPECT_TRUE(f2.keys[kLeftCtrl]);
    EXPECT_FALSE(f2.buttons[0]);
    EXPECT_FALSE(f2.keys[kA]);
    EXPECT_EQ(f2.events, 1u);
    const InputFrame f3 = q.next_frame();
    EXPECT_TRUE(f3.keys[kA]);
}

// xdotool's ctrl+L, its ctrl pressed a frame before: L down and ctrl's release must not share a
// frame (ImGui would see an L without ctrl), nor L up and ctrl up; ctrl down and L down may.
TEST(InputQueue, AModifiersChangeWaitsBehindAnotherKeys) {
    constexpr int kL = 76;
    InputQueue q;
    q.push(InputEvent::key(kLeftCtrl, true));
    EXPECT_TRUE(q.next_frame().keys[kLeftCtrl]);
    q.push(InputEvent::key(kL, true));
    q.push(InputEvent::key(kL, false));
    q.push(InputEvent::key(kLeftCtrl, false));
    const InputFrame f1 = q.next_frame();
    EXPECT_TRUE(f1.keys[kL]);
    EXPECT_TRUE(f1.keys[kLeftCtrl]);
    EXPECT_EQ(f1.events, 1u);
    const InputFrame f2 = q.next_frame();  // L's release; ctrl's waits behind it
    EXPECT_FALSE(f2.keys[kL]);
    EXPECT_TRUE(f2.keys[kLeftCtrl]);
    EXPECT_EQ(f2.events, 1u);
    EXPECT_FALSE(q.next_frame().keys[kLeftCtrl]);
    // Pressed together, ctrl first: one frame. Released ctrl first (as the window saw it once):
    // ctrl's release still waits behind L's press.
    q.push(InputEvent::key(kLeftCtrl, true));
    q.push(InputEvent::key(kL, true));
    EXPECT_EQ(q.next_frame().events, 2u);
    q.push(InputEvent::key(kL, false));
    EXPECT_EQ(q.next_frame().events, 1u);
    q.push(InputEvent::key(kL, true));
    q.push(InputEvent::key(kLeftCtrl, false));
    q.push(InputEvent::key(kL, false));
    const InputFrame f3 = q.next_frame();
    EXPECT_TRUE(f3.keys[kL]);
    EXPECT_TRUE(f3.keys[kLeftCtrl]);
}

// Wheel steps in one frame add up; a click after them waits, as does a step after a click.
TEST(InputQueue, WheelStepsAddUpAndClicksSplitThem) {
    InputQueue q;
    q.push(InputEvent::wheel({0.0f, 1.0f}));
    q.push(InputEvent::wheel({0.5f, 2.0f}));
    q.push(InputEvent::button(1, true));
    q.push(InputEvent::wheel({0.0f, -1.0f}));
    const InputFrame f1 = q.next_frame();
    EXPECT_EQ(f1.wheel, glm::vec2(0.5f, 3.0f));
    EXPECT_FALSE(f1.buttons[1]);
    const InputFrame f2 = q.next_frame();
    EXPECT_TRUE(f2.buttons[1]);
    EXPECT_EQ(f2.wheel, glm::vec2(0.0f));
    const InputFrame f3 = q.next_frame();
    EXPECT_EQ(f3.wheel, glm::vec2(0.0f, -1.0f));
    EXPECT_TRUE(f3.buttons[1]);  // still held
}

// A repeated press (a key held: the system repeats it) changes nothing and stops nothing.
TEST(InputQueue, ARepeatedPressDoesNotSplitTheFrame) {
    InputQueue q;
    q.push(InputEvent::key(kA, true));
    q.push(InputEvent::key(kA, true));
    q.push(InputEvent::text(U'a'));
    const InputFrame f = q.next_frame();
    EXPECT_EQ(f.events, 3u);
    EXPECT_EQ(f.text, U"a");
}

// While the focus moves, a frame takes nothing and keeps what is held; the events then follow.
TEST(InputQueue, AnUnchangedFrameKeepsTheEventsForLater) {
    InputQueue q;
    q.push(InputEvent::key(kLeftCtrl, true));
    EXPECT_EQ(q.next_frame().events, 1u);
    q.push(InputEvent::text(U'z'));
    const InputFrame held = q.unchanged();
    EXPECT_TRUE(held.keys[kLeftCtrl]);
    EXPECT_EQ(held.text, U"");
    EXPECT_EQ(held.events, 0u);
    EXPECT_EQ(q.pending(), 1u);
    EXPECT_EQ(q.next_frame().text, U"z");
}

// Codes outside ImGui's arrays are refused at the door, not queued.
TEST(InputQueue, OutOfRangeCodesAreRefused) {
    InputQueue q;
    q.push(InputEvent::key(-1, true));
    q.push(InputEvent::key(kInputKeys, true));
    q.push(InputEvent::button(kInputButtons, true));
    q.push(InputEvent::key(kA, true));
    EXPECT_EQ(q.refused(), 3u);
    EXPECT_EQ(q.received(), 1u);
    EXPECT_EQ(q.pending(), 1u);
}

}  // namespace
}  // namespace previs
