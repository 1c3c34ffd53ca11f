// Cameras saved with the show through the show session ("save camera NAME", the window's presets):
// listed after the venue's, found by name, replaced under their name, deleted; every edit undoes
// and redoes, and each refusal is one line that changes nothing.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "previs/core/saved_camera.hpp"
#include "previs/core/show_session.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

const ShowSession::Time kT0 = ShowSession::Time{} + 1000s;

const Camera kFoh{.name = "foh", .position = {0, -10, 3}, .target = {0, 0, 1}, .fov_deg = 40};
const Camera kBalcony{.name = "balcony", .position = {1.5f, -12.25f, 6}, .target = {0, 0.5f, 1}, .fov_deg = 35.5f};
const Camera kWings{.name = "wings", .position = {9, 0, 3}, .target = {0, 0, 1}, .fov_deg = 45};

Show venue_with_foh() {
    Show show;
    show.venue.cameras = {kFoh};
    return show;
}

std::vector<std::string> names(const Show& show) {
    std::vector<std::string> out;
    for (const Camera& c : show.cameras()) out.push_back(c.name);
    return out;
}

TEST(SavedCamera, ListedAfterTheVenuesAndFoundByName) {
    Show show = venue_with_foh();
    ASSERT_TRUE(save_camera(show, kBalcony));
    ASSERT_TRUE(save_camera(show, kWings));
    EXPECT_EQ(names(show), (std::vector<std::string>{"foh", "balcony", "wings"}));
    EXPECT_EQ(show.camera_count(), 3u);
    EXPECT_EQ(show.find_camera("foh"), std::optional<std::size_t>(0));
    EXPECT_EQ(show.find_camera("wings"), std::optional<std::size_t>(2));
    EXPECT_EQ(show.camera(1), kBalcony);
    EXPECT_EQ(show.find_camera("nope"), std::nullopt);

    // Saved again under its name: the new view in its place.
    Camera moved = kBalcony;
    moved.position = {2, -11, 5};
    ASSERT_TRUE(save_camera(show, moved));
    EXPECT_EQ(show.saved_cameras, (std::vector<Camera>{moved, kWings}));
}

TEST(SavedCamera, RefusalsAreOneLineAndChangeNothing) {
    Show show = venue_with_foh();
    ASSERT_TRUE(save_camera(show, kBalcony));
    Camera foh = kWings;
    foh.name = "foh";
    EXPECT_EQ(save_camera(show, foh).error().message,
              "save camera: \"foh\" is a camera of the venue file, which the show does not change; give another name");
    Camera unnamed = kWings;
    unnamed.name.clear();
    EXPECT_EQ(save_camera(show, unnamed).error().message, "save camera: expected a camera name");
    Camera long_name = kWings;
    long_name.name = std::string(300, 'w');
    EXPECT_EQ(save_camera(show, long_name).error().message,
              "save camera: name: 300 bytes \"" + std::string(77, 'w') + "...\": at most 255");
    EXPECT_EQ(delete_saved_camera(show, "foh").error().message,
              "delete camera: \"foh\" is a camera of the venue file, not of the show");
    EXPECT_EQ(delete_saved_camera(show, "wings").error().message, "delete camera: no saved camera \"wings\"");
    EXPECT_EQ(show.venue.cameras, std::vector<Camera>{kFoh});
    EXPECT_EQ(show.saved_cameras, std::vector<Camera>{kBalcony});
}

TEST(SavedCamera, SaveAndDeleteUndoAndRedo) {
    ShowSession session(venue_with_foh(), {}, {}, kT0);
    EXPECT_FALSE(session.show_clock().pending());
    ASSERT_TRUE(session.save_camera(kBalcony, kT0 + 1s));
    session.commit(kT0 + 1s);
    EXPECT_TRUE(session.show_clock().pending()) << "a saved camera is a change of the show, autosaved and saved";
    ASSERT_TRUE(session.save_camera(kWings, kT0 + 2s));
    session.commit(kT0 + 2s);
    ASSERT_TRUE(session.delete_saved_camera("balcony", kT0 + 3s));
    session.commit(kT0 + 3s);
    EXPECT_EQ(names(session.show()), (std::vector<std::string>{"foh", "wings"}));

    session.undo(kT0 + 4s);  // balcony back, in its place
    EXPECT_EQ(session.show().saved_cameras, (std::vector<Camera>{kBalcony, kWings}));
    session.undo(kT0 + 5s);
    EXPECT_EQ(session.show().saved_cameras, std::vector<Camera>{kBalcony});
    session.undo(kT0 + 6s);
    EXPECT_TRUE(session.show().saved_cameras.empty());
    EXPECT_EQ(names(session.show()), std::vector<std::string>{"foh"});

    session.redo(kT0 + 7s);
    EXPECT_EQ(session.show().saved_cameras, std::vector<Camera>{kBalcony});
    session.redo(kT0 + 8s);
    session.redo(kT0 + 9s);
    EXPECT_EQ(session.show().saved_cameras, std::vector<Camera>{kWings});

    // A refused edit is no step.
    const std::size_t steps = session.history().undo_steps();
    EXPECT_FALSE(session.save_camera(Camera{.name = "foh"}, kT0 + 10s));
    session.commit(kT0 + 10s);
    EXPECT_EQ(session.history().undo_steps(), steps);
}

}  // namespace
}  // namespace previs
