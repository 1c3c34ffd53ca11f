// aim_at and follow: the beam axis through the target, checked against the renderer's head
// transform and against the independent quaternion model in reference_projection.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "previs/core/aim.hpp"
#include "previs/core/rig_motion.hpp"
#include "previs/core/view_pick.hpp"
#include "previs/core/show.hpp"
#include "previs/core/projector.hpp"
#include "reference_projection.hpp"

namespace previs {
namespace {

Fixture make_fixture(glm::vec3 position, glm::vec3 mounting_deg) {
    Fixture f;
    f.number = 1;
    f.name = "Spot";
    f.mode = "Basic";
    f.position = position;
    f.mounting_deg = mounting_deg;
    return f;
}

FixtureType make_type(float pan_range = 540.0f, float tilt_range = 270.0f) {
    FixtureType t;
    t.pan_range_deg = pan_range;
    t.tilt_range_deg = tilt_range;
    t.pan_speed_deg_s = 240.0f;
    t.tilt_speed_deg_s = 200.0f;
    return t;
}

Spot spot_of(const Fixture& f, PanTilt pt) {
    Spot s;
    s.position = f.position;
    s.mounting_deg = f.mounting_deg;
    s.pan_deg = pt.pan_deg;
    s.tilt_deg = pt.tilt_deg;
    return s;
}

// Distance from `target` to the beam axis line, and whether it lies in front of the lens; for
// the reference model and for the renderer's head transform.
struct AxisCheck {
    double distance;
    double depth;
};
AxisCheck reference_check(const Fixture& f, PanTilt pt, glm::vec3 target) {
    const glm::dvec3 beam = test::reference_axes(spot_of(f, pt)).beam;
    const glm::dvec3 offset = glm::dvec3(target) - glm::dvec3(f.position);
    return {glm::length(glm::cross(offset, beam)), glm::dot(offset, beam)};
}
AxisCheck renderer_check(const Fixture& f, PanTilt pt, glm::vec3 target) {
    const glm::dmat4 head(head_transform(spot_of(f, pt)));
    const glm::dvec3 beam = -glm::normalize(glm::dvec3(head[2]));
    const glm::dvec3 offset = glm::dvec3(target) - glm::dvec3(head[3]);
    return {glm::length(glm::cross(offset, beam)), glm::dot(offset, beam)};
}

// The tilt (0..180) the target needs, from the reference model's base orientation.
double needed_tilt_deg(const Fixture& f, glm::vec3 target) {
    const glm::dvec3 down = test::reference_axes(spot_of(f, {0, 0})).beam;  // base -Z
    const glm::dvec3 offset = glm::normalize(glm::dvec3(target) - glm::dvec3(f.position));
    return glm::degrees(std::acos(std::clamp(glm::dot(offset, down), -1.0, 1.0)));
}

double travel_time(const FixtureType& t, PanTilt from, double pan, double tilt) {
    return std::max(std::abs(pan - from.pan_deg) / t.pan_speed_deg_s,
                    std::abs(tilt - from.tilt_deg) / t.tilt_speed_deg_s);
}

// `result` is within the ranges, and none of its equivalents within the ranges (pan + k * 360
// with the same tilt, pan + 180 + k * 360 with the tilt negated) is quicker to reach.
void expect_nearest_valid(const FixtureType& t, PanTilt current, PanTilt result, const std::string& where) {
    const double half_pan = t.pan_range_deg / 2.0, half_tilt = t.tilt_range_deg / 2.0;
    EXPECT_LE(std::abs(result.pan_deg), half_pan) << where;
    EXPECT_LE(std::abs(result.tilt_deg), half_tilt) << where;
    const double mine = travel_time(t, current, result.pan_deg, result.tilt_deg);
    for (int k = -3; k <= 3; ++k) {
        for (const bool flip : {false, true}) {
            const double pan = result.pan_deg + (flip ? 180.0 : 0.0) + 360.0 * k;
            const double tilt = flip ? -result.tilt_deg : result.tilt_deg;
            if (std::abs(pan) > half_pan || std::abs(tilt) > half_tilt) continue;
            EXPECT_LE(mine, travel_time(t, current, pan, tilt) + 1e-6)
                << where << ": (" << pan << ", " << tilt << ") is nearer than (" << result.pan_deg << ", "
                << result.tilt_deg << ")";
        }
    }
}

TEST(Aim, RoundTripForRandomFixturesAndTargets) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), angle(-180.0f, 180.0f);
    const FixtureType type = make_type();
    const glm::vec3 mountings[] = {{0, 0, 0}, {180, 0, 0}, {0, 90, 0}, {90, 0, 0}, {0, -90, 0}};
    int aimed = 0, unreachable = 0;
    for (int pose = 0; pose < 400; ++pose) {
        const glm::vec3 mounting = pose < 250 ? mountings[pose % 5] : glm::vec3(angle(rng), angle(rng) / 2, angle(rng));
        const Fixture f = make_fixture({unit(rng) * 8, unit(rng) * 8, 4 + unit(rng) * 3}, mounting);
        for (int k = 0; k < 10; ++k) {
            const glm::vec3 target{unit(rng) * 12, unit(rng) * 12, 2 + unit(rng) * 4};
            const PanTilt current{unit(rng) * 270, unit(rng) * 135};
            const std::string where = "pose " + std::to_string(pose) + " target " + std::to_string(k);
            const std::optional<PanTilt> pt = aim_at(f, type, target, current);
            if (!pt) {
                // Only the cone within 45 degrees of the base's up is out of a 270 degree tilt.
                EXPECT_GT(needed_tilt_deg(f, target), 135.0 - 1e-3) << where;
                ++unreachable;
                continue;
            }
            ++aimed;
            const AxisCheck ref = reference_check(f, *pt, target);
            EXPECT_LT(ref.distance, 1e-4) << where;
            EXPECT_GT(ref.depth, 0.0) << where;
            const AxisCheck ren = renderer_check(f, *pt, target);
            EXPECT_LT(ren.distance, 1e-4) << where;
            EXPECT_GT(ren.depth, 0.0) << where;
            expect_nearest_valid(type, current, *pt, where);
        }
    }
    EXPECT_GT(aimed, 3000);
    EXPECT_GT(unreachable, 0);  // standing and sideways fixtures do meet the unreachable cone
}

TEST(Aim, HungFixtureKnownAngles) {
    const FixtureType type = make_type();
    const Fixture f = make_fixture({0, 0, 5}, {0, 0, 0});
    // Towards +X and 45 degrees down: tilt 45 with pan -90 (or 90 with tilt -45).
    const std::optional<PanTilt> a = aim_at(f, type, {1, 0, 4}, {-80, 40});
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->pan_deg, -90.0f, 1e-4f);
    EXPECT_NEAR(a->tilt_deg, 45.0f, 1e-4f);
    const std::optional<PanTilt> b = aim_at(f, type, {1, 0, 4}, {80, -40});
    ASSERT_TRUE(b);
    EXPECT_NEAR(b->pan_deg, 90.0f, 1e-4f);
    EXPECT_NEAR(b->tilt_deg, -45.0f, 1e-4f);
    // Towards +Y, horizontal: pan 0, tilt 90.
    const std::optional<PanTilt> c = aim_at(f, type, {0, 3, 5}, {10, 80});
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->pan_deg, 0.0f, 1e-4f);
    EXPECT_NEAR(c->tilt_deg, 90.0f, 1e-4f);
}

TEST(Aim, PicksTheSolutionNearestCurrent) {
    const FixtureType type = make_type(540.0f, 270.0f);
    const Fixture f = make_fixture({0, 0, 5}, {0, 0, 0});
    // A target at base pan 100, tilt 45: (100, 45), (-260, 45) and (-80, -45) lie in range.
    const double p = glm::radians(100.0), t = glm::radians(45.0);
    const glm::vec3 target = glm::vec3(
        glm::dvec3(0, 0, 5) + 3.0 * glm::dvec3(-std::sin(p) * std::sin(t), std::cos(p) * std::sin(t), -std::cos(t)));
    const auto expect_aim = [&](PanTilt current, float pan, float tilt) {
        const std::optional<PanTilt> r = aim_at(f, type, target, current);
        ASSERT_TRUE(r);
        EXPECT_NEAR(r->pan_deg, pan, 1e-3f) << "from " << current.pan_deg << ", " << current.tilt_deg;
        EXPECT_NEAR(r->tilt_deg, tilt, 1e-3f) << "from " << current.pan_deg << ", " << current.tilt_deg;
    };
    expect_aim({90, 40}, 100, 45);
    expect_aim({-250, 40}, -260, 45);
    expect_aim({-90, -40}, -80, -45);
    expect_aim({260, -40}, 100, 45);  // (280, -45) would be quicker but is out of range
}

TEST(Aim, WideRangeKeepsToTheSideOfCurrent) {
    const FixtureType type = make_type(720.0f, 270.0f);
    const Fixture f = make_fixture({2, -1, 6}, {0, 0, 0});
    // Base pan -60 (also +300) and base pan +60 (also -300), tilt 60.
    for (const double base : {-60.0, 60.0}) {
        const double p = glm::radians(base), t = glm::radians(60.0);
        const glm::vec3 target =
            glm::vec3(glm::dvec3(f.position) +
                      5.0 * glm::dvec3(-std::sin(p) * std::sin(t), std::cos(p) * std::sin(t), -std::cos(t)));
        const std::optional<PanTilt> up = aim_at(f, type, target, {310, 55});
        const std::optional<PanTilt> down = aim_at(f, type, target, {-310, 55});
        ASSERT_TRUE(up && down);
        if (base < 0) {
            EXPECT_NEAR(up->pan_deg, 300.0f, 1e-3f);
            EXPECT_NEAR(down->pan_deg, -60.0f - 180.0f, 1e-3f);  // -240 with tilt -60: 70 deg away
            EXPECT_NEAR(down->tilt_deg, -60.0f, 1e-3f);
        } else {
            EXPECT_NEAR(down->pan_deg, -300.0f, 1e-3f);
            EXPECT_NEAR(up->pan_deg, 240.0f, 1e-3f);
            EXPECT_NEAR(up->tilt_deg, -60.0f, 1e-3f);
        }
        const std::optional<PanTilt> near_up = aim_at(f, type, target, {base > 0 ? 300.0f - 360.0f : 300.0f, 60});
        ASSERT_TRUE(near_up);
        EXPECT_NEAR(near_up->tilt_deg, 60.0f, 1e-3f);
        for (const PanTilt& r : {*up, *down}) {
            EXPECT_LT(reference_check(f, r, target).distance, 1e-4);
            EXPECT_GT(reference_check(f, r, target).depth, 0.0);
        }
        expect_nearest_valid(type, {310, 55}, *up, "up");
        expect_nearest_valid(type, {-310, 55}, *down, "down");
    }
}

TEST(Aim, TargetOnThePanAxisKeepsCurrentPan) {
    const FixtureType type = make_type();
    const Fixture hung = make_fixture({1, 2, 6}, {0, 0, 0});
    const std::optional<PanTilt> below = aim_at(hung, type, {1, 2, 0}, {123, 30});
    ASSERT_TRUE(below);
    EXPECT_FLOAT_EQ(below->pan_deg, 123.0f);
    EXPECT_NEAR(below->tilt_deg, 0.0f, 1e-6f);
    const std::optional<PanTilt> clamped = aim_at(hung, type, {1, 2, 0}, {300, 30});
    ASSERT_TRUE(clamped);
    EXPECT_FLOAT_EQ(clamped->pan_deg, 270.0f);  // the nearest pan the range allows

    // Straight up is behind a hung fixture: out of a 270 degree tilt, reachable with 360.
    EXPECT_FALSE(aim_at(hung, type, {1, 2, 10}, {0, 0}));
    const std::optional<PanTilt> up = aim_at(hung, make_type(540, 360), {1, 2, 10}, {-20, -100});
    ASSERT_TRUE(up);
    EXPECT_FLOAT_EQ(up->pan_deg, -20.0f);
    EXPECT_NEAR(up->tilt_deg, -180.0f, 1e-4f);
    EXPECT_GT(reference_check(hung, *up, {1, 2, 10}).depth, 0.0);

    // A standing fixture's pan axis points up.
    const Fixture standing = make_fixture({0, 0, 0}, {180, 0, 0});
    const std::optional<PanTilt> top = aim_at(standing, type, {0, 0, 8}, {45, 10});
    ASSERT_TRUE(top);
    EXPECT_FLOAT_EQ(top->pan_deg, 45.0f);
    EXPECT_NEAR(top->tilt_deg, 0.0f, 1e-6f);
}

TEST(Aim, UnreachableWithinARestrictedTiltRange) {
    const FixtureType narrow = make_type(540.0f, 90.0f);  // tilt -45..45
    const Fixture f = make_fixture({0, 0, 5}, {0, 0, 0});
    EXPECT_FALSE(aim_at(f, narrow, {4, 0, 5}, {0, 0}));     // horizontal: tilt 90
    EXPECT_FALSE(aim_at(f, narrow, {3.1f, 0, 2}, {0, 0}));  // tilt 45 + a little
    ASSERT_TRUE(aim_at(f, narrow, {2.9f, 0, 2}, {0, 0}));   // just inside
    EXPECT_LE(std::abs(aim_at(f, narrow, {2.9f, 0, 2}, {0, 0})->tilt_deg), 45.0f);
    EXPECT_FALSE(aim_at(f, make_type(), f.position, {0, 0}));  // the lens itself
}

TEST(Aim, RestrictedPanRangeUsesTheFlippedSolution) {
    const FixtureType t = make_type(180.0f, 270.0f);  // pan -90..90
    const Fixture f = make_fixture({0, 0, 5}, {0, 0, 0});
    // Towards -Y needs pan 180 with tilt 45, or pan 0 with tilt -45.
    const std::optional<PanTilt> r = aim_at(f, t, {0, -1, 4}, {170, 45});
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->pan_deg, 0.0f, 1e-4f);
    EXPECT_NEAR(r->tilt_deg, -45.0f, 1e-4f);
}

TEST(Follow, NeverExceedsSpeedTimesDt) {
    const FixtureType t = make_type();  // 240 and 200 deg/s
    const PanTilt target{200, -100};
    PanTilt p{-100, 50};
    const float dt = 0.05f;
    int steps = 0;
    while ((p.pan_deg != target.pan_deg || p.tilt_deg != target.tilt_deg) && steps < 1000) {
        const PanTilt next = follow(p, target, t, dt);
        EXPECT_LE(std::abs(next.pan_deg - p.pan_deg), t.pan_speed_deg_s * dt + 1e-4f);
        EXPECT_LE(std::abs(next.tilt_deg - p.tilt_deg), t.tilt_speed_deg_s * dt + 1e-4f);
        // Monotonic: never past the target.
        EXPECT_LE(next.pan_deg, target.pan_deg);
        EXPECT_GE(next.tilt_deg, target.tilt_deg);
        p = next;
        ++steps;
    }
    EXPECT_EQ(p.pan_deg, target.pan_deg);  // arrives exactly
    EXPECT_EQ(p.tilt_deg, target.tilt_deg);
    EXPECT_EQ(steps, 25);  // 300 deg at 12 per step; tilt (150 at 10) arrives first
}

TEST(Follow, AxesMoveIndependently) {
    const FixtureType t = make_type();
    const PanTilt r = follow({0, 0}, {100, -3}, t, 0.1f);
    EXPECT_FLOAT_EQ(r.pan_deg, 24.0f);
    EXPECT_FLOAT_EQ(r.tilt_deg, -3.0f);                       // within reach: exactly there
    const PanTilt near = follow({0, 0}, {20, -15}, t, 0.1f);  // within reach, not a multiple
    EXPECT_EQ(near.pan_deg, 20.0f);
    EXPECT_EQ(near.tilt_deg, -15.0f);
    const PanTilt s = follow({0, 0}, {-100, 50}, t, 0.1f);
    EXPECT_FLOAT_EQ(s.pan_deg, -24.0f);
    EXPECT_FLOAT_EQ(s.tilt_deg, 20.0f);
}

TEST(Follow, RandomStepsStayWithinReachAndNeverOvershoot) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pan(-270, 270), tilt(-135, 135), dt(0.0f, 0.5f);
    const FixtureType t = make_type();
    for (int i = 0; i < 2000; ++i) {
        const PanTilt from{pan(rng), tilt(rng)}, to{pan(rng), tilt(rng)};
        const float h = dt(rng);
        const PanTilt next = follow(from, to, t, h);
        const float reach[2] = {t.pan_speed_deg_s * h, t.tilt_speed_deg_s * h};
        const float a[3][2] = {{from.pan_deg, from.tilt_deg}, {to.pan_deg, to.tilt_deg}, {next.pan_deg, next.tilt_deg}};
        for (int axis = 0; axis < 2; ++axis) {
            const float delta = a[1][axis] - a[0][axis];
            const float moved = a[2][axis] - a[0][axis];
            EXPECT_LE(std::abs(moved), reach[axis] * (1 + 1e-6f) + 1e-4f) << i;
            if (std::abs(delta) <= reach[axis]) {
                EXPECT_EQ(a[2][axis], a[1][axis]) << i << " axis " << axis;  // exactly there
            } else {
                EXPECT_NEAR(std::abs(moved), reach[axis], 1e-3f) << i;  // full speed
                EXPECT_GT(moved * delta, 0.0f) << i;                    // towards the target
                EXPECT_LT(std::abs(moved), std::abs(delta)) << i;       // not past it
            }
        }
    }
}

// Two heads 1 m apart at 5 m, bodies 0.4 m tall: a ray down through each picks it, the nearer when
// a ray meets both; aiming the selection at a point on the floor puts only the selected heads
// there, through the programmer, and leaves a head that cannot reach it alone.
TEST(ViewPick, PicksTheNearestBodyAndAimsTheSelection) {
    Show show;
    FixtureType t = make_type();
    t.body_size = {0.3f, 0.3f, 0.4f};
    show.rig.types = {t, make_type(0.0f, 0.0f)};
    show.rig.fixtures = {make_fixture({0, 0, 5}, {0, 0, 0}), make_fixture({1, 0, 5}, {0, 0, 0}),
                         make_fixture({2, 0, 5}, {0, 0, 0})};
    show.rig.fixtures[2].type = 1;  // fixed: pan and tilt travel 0
    show.fixture_states.resize(3);
    EXPECT_EQ(pick_fixture(show.rig, {{1, 0, 10}, {0, 0, -1}}), 1u);
    EXPECT_EQ(pick_fixture(show.rig, {{-5, 0, 5}, {1, 0, 0}}), 0u);  // meets 0, then 1
    EXPECT_EQ(pick_fixture(show.rig, {{0.5f, 0, 10}, {0, 0, -1}}), std::nullopt);

    const Stage::Time now{};
    Stage stage(show.fixture_states);
    const std::size_t selection[] = {1, 2};
    aim_programmer(show, stage, selection, {1, 0, 0}, now);  // straight below 1: pan and tilt 0
    EXPECT_EQ(stage.held(Source::programmer, 0), ParamSet{});
    EXPECT_EQ(stage.held(Source::programmer, 1), param_bit(Param::Pan) | param_bit(Param::Tilt));
    EXPECT_NEAR(stage.resolve(1, now).tilt_deg, 0.0f, 1e-4f);
    aim_programmer(show, stage, selection, {1, 3, 0}, now);
    const PanTilt expected = *aim_at(show.rig.fixtures[1], t, {1, 3, 0}, {0, 0});
    EXPECT_FLOAT_EQ(stage.resolve(1, now).pan_deg, expected.pan_deg);
    EXPECT_FLOAT_EQ(stage.resolve(1, now).tilt_deg, expected.tilt_deg);
    EXPECT_EQ(stage.held(Source::programmer, 2), ParamSet{});  // cannot reach it: left alone
}

TEST(Follow, BigDtJumpsToTarget) {
    const FixtureType t = make_type();
    const PanTilt r = follow({-270, 135}, {270, -135}, t, 10.0f);
    EXPECT_EQ(r.pan_deg, 270.0f);
    EXPECT_EQ(r.tilt_deg, -135.0f);
    const PanTilt still = follow({5, 6}, {100, 100}, t, 0.0f);
    EXPECT_EQ(still.pan_deg, 5.0f);
    EXPECT_EQ(still.tilt_deg, 6.0f);
}

}  // namespace
}  // namespace previs

namespace previs {
namespace {

TEST(RigMotion, HeadsTravelAtTheirSpeedTowardsTheTargets) {
    Show show;
    FixtureType type;
    type.pan_speed_deg_s = 100.0f;
    type.tilt_speed_deg_s = 50.0f;
    show.rig.types.push_back(type);
    Fixture fixture;
    fixture.number = 1;
    show.rig.fixtures.push_back(fixture);
    show.fixture_states.push_back(FixtureState{});
    std::vector<FixtureState>& targets = show.fixture_states;
    RigMotion motion(targets);
    targets[0].pan_deg = 90.0f;
    targets[0].tilt_deg = 90.0f;
    targets[0].dimmer = 0.5f;
    motion.step(show.rig, targets, 0.5f, false);
    EXPECT_FLOAT_EQ(motion.states(targets)[0].pan_deg, 50.0f);
    EXPECT_FLOAT_EQ(motion.states(targets)[0].tilt_deg, 25.0f);
    EXPECT_FLOAT_EQ(motion.states(targets)[0].dimmer, 0.5f);  // everything but pan and tilt is there at once
    motion.step(show.rig, targets, 10.0f, false);
    EXPECT_FLOAT_EQ(motion.states(targets)[0].pan_deg, 90.0f);
    targets[0].pan_deg = -90.0f;
    motion.step(show.rig, targets, 0.01f, true);
    EXPECT_FLOAT_EQ(motion.states(targets)[0].pan_deg, -90.0f);
}

}  // namespace
}  // namespace previs
