// The light limit: a rig's light count is what frame_spots gives the renderer (a hazer's dark spot
// included), and a rig past kMaxLights is refused by validate_rig and by the rig edits with one
// exact line, while one at the limit is valid.
#include <gtest/gtest.h>

#include <string>

#include "previs/core/light_count.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/show.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using test::dimmer_type;
using test::fixture;

// `count` one-slot dimmers numbered from 1, 512 to a universe.
Rig dimmers(std::size_t count) {
    Rig rig;
    rig.types.push_back(dimmer_type());
    for (std::size_t i = 0; i < count; ++i)
        rig.fixtures.push_back(
            fixture(int(i) + 1, "D " + std::to_string(i + 1), "1ch", 1 + int(i / 512), 1 + int(i % 512)));
    return rig;
}

std::string error_of(const Result<void>& r) { return r ? std::string("(valid)") : r.error().message; }
std::string error_of(const Result<RigEdit>& r) { return r ? std::string("(valid)") : r.error().message; }

TEST(LightCount, IsTheSpotsTheRendererDraws) {
    Show show;
    show.gobos.push_back({"open", Image{}});
    show.rig = dimmers(2);
    FixtureType hazer = dimmer_type();
    hazer.name = "Hazer";
    hazer.luminous_flux_lm = 0.0f;
    hazer.haze_percent = 50.0f;
    show.rig.types.push_back(hazer);
    show.rig.fixtures.push_back(fixture(3, "Hazer", "1ch", 1, 3, 1));
    show.fixture_states.resize(3);
    EXPECT_EQ(light_count(show.rig), 3u);
    EXPECT_EQ(frame_spots(show, 0.0, 0.0).size(), light_count(show.rig));
}

TEST(LightCount, PastTheLimitIsRefused) {
    EXPECT_EQ(kMaxLights, 16384u);
    EXPECT_EQ(error_of(check_light_count(16384)), "(valid)");
    EXPECT_EQ(error_of(check_light_count(16385)), "16385 lights, more than the 16384 a show may have");

    Rig rig = dimmers(kMaxLights);
    EXPECT_EQ(error_of(validate_rig(rig)), "(valid)");
    EXPECT_EQ(error_of(plan_add(rig, {.type = 0, .count = 1})), "16385 lights, more than the 16384 a show may have");
    rig.fixtures.push_back(fixture(20000, "one more", "1ch", 40, 1));
    EXPECT_EQ(error_of(validate_rig(rig)), "16385 lights, more than the 16384 a show may have");
}

}  // namespace
}  // namespace previs
