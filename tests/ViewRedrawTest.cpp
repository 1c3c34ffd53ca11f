// When the window's 3D view is drawn again: only when something it shows changed since the
// picture it holds was drawn.
#include <gtest/gtest.h>

#include "previs/core/view_redraw.hpp"

namespace previs {
namespace {

ViewKey demo_view() {
    ViewKey key;
    Spot spot;
    spot.name = "101";
    spot.position = {-3.0f, -1.5f, 6.0f};
    spot.intensity = 0.8f;
    key.spots = {spot, spot};
    key.spots[1].name = "102";
    key.air.haze_percent = 20.0f;
    key.camera = {.name = "front", .position = {0.0f, -15.0f, 5.0f}, .target = {0.0f, 0.0f, 1.0f}, .fov_deg = 45.0f};
    key.origin = {340, 270};
    key.size = {920, 630};
    key.render_size = {920, 630};
    key.exposure_ev100 = 6.0f;
    return key;
}

TEST(ViewRedraw, TheFirstFrameIsDrawn) { EXPECT_TRUE(view_changed(std::nullopt, demo_view())); }

// Typing, hovering, opening a panel: nothing the view shows changed.
TEST(ViewRedraw, AnUnchangedViewIsNotDrawnAgain) {
    const ViewKey drawn = demo_view();
    EXPECT_FALSE(view_changed(drawn, demo_view()));
    EXPECT_FALSE(view_moved(drawn, demo_view()));
}

// Each source of change redraws: a fade step (a spot's dimmer), a head moving, the haze, the
// camera, the view's size (a panel resized), the mode, the show reloaded.
TEST(ViewRedraw, EachChangeRedraws) {
    const ViewKey drawn = demo_view();
    auto changed = [&](auto edit) {
        ViewKey now = demo_view();
        edit(now);
        return view_changed(drawn, now);
    };
    EXPECT_TRUE(changed([](ViewKey& k) { k.spots[1].intensity = 0.81f; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.spots[0].pan_deg = 0.5f; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.spots.pop_back(); }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.air.haze_percent = 28.0f; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.camera.position.x = 0.01f; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.camera.fov_deg = 40.0f; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.size.x = 900; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.origin.y = 250; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.mode = 4; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.debug_spot = 1; }));
    EXPECT_TRUE(changed([](ViewKey& k) { k.loads = 1; }));
}

// Back to full resolution once the motion stops: the picture redraws at the new render size,
// though it did not move.
TEST(ViewRedraw, ANewRenderScaleRedrawsWithoutMoving) {
    ViewKey drawn = demo_view();
    drawn.render_size = {460, 315};
    const ViewKey now = demo_view();
    EXPECT_TRUE(view_changed(drawn, now));
    EXPECT_FALSE(view_moved(drawn, now));
}

// An automatic exposure settling by steps below 0.01 EV does not redraw each frame; once it has
// drifted 0.01 EV from the picture it does.
TEST(ViewRedraw, ExposureStepsBelowAHundredthOfAnEvWait) {
    const ViewKey drawn = demo_view();
    ViewKey now = demo_view();
    now.exposure_ev100 = 6.005f;
    EXPECT_FALSE(view_changed(drawn, now));
    now.exposure_ev100 = 6.02f;
    EXPECT_TRUE(view_changed(drawn, now));
    now.exposure_ev100 = 5.98f;
    EXPECT_TRUE(view_changed(drawn, now));
}

}  // namespace
}  // namespace previs
