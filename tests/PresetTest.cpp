// Presets through the show session, with literal values: per-type and per-fixture values applied,
// a stage point solved with aim_at and solved again when the fixture is re-hung, the programmer's
// references recorded into cues, stores from the programmer, and an edit of a preset changing the
// still of every cue that refers to it and of no other.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "previs/core/aim.hpp"
#include "previs/core/show_session.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
using test::fixture;

const ShowSession::Time kT0 = ShowSession::Time{} + 1000s;

// Spots 101 at (0, 0, 5), 102 at (2, 0, 5) and 103 at (-2, 0, 5), hung (pan 540, tilt 270), and
// a dimmer 201.
Show spots_and_a_dimmer() {
    Show show;
    show.rig.types = {test::make_type("Spot", {{"16ch", 16}}), test::dimmer_type()};
    show.rig.fixtures = {fixture(101, "Spot 1", "16ch", 1, 1), fixture(102, "Spot 2", "16ch", 1, 17),
                         fixture(103, "Spot 3", "16ch", 1, 33), fixture(201, "Dimmer 1", "1ch", 1, 100, 1)};
    show.rig.fixtures[0].position = {0.0f, 0.0f, 5.0f};
    show.rig.fixtures[1].position = {2.0f, 0.0f, 5.0f};
    show.rig.fixtures[2].position = {-2.0f, 0.0f, 5.0f};
    show.type_refs = {{"spot", "spot.json"}, {"dimmer", "dimmer.json"}};
    show.fixture_states.resize(4);
    return show;
}

PresetValue dimmer_at(float level) {
    PresetValue v{.params = param_bit(Param::Dimmer)};
    v.values.dimmer = level;
    return v;
}

// Intensity 1: every spot at 50 %, 102 at 80 %.
Preset intensity_1() {
    return {.feature = Feature::intensity,
            .number = 1,
            .name = "Half",
            .fixtures = {{1, dimmer_at(0.8f)}},
            .types = {{0, dimmer_at(0.5f)}}};
}

const std::vector<CellRef> kAll{{0}, {1}, {2}, {3}};

float programmer_dimmer(const ShowSession& s, std::size_t f) { return s.stage().resolve(f, kT0 + 1h).dimmer; }

TEST(Preset, PerTypeValuesServeFixturesWithoutTheirOwn) {
    Show show = spots_and_a_dimmer();
    show.presets = {intensity_1()};
    ShowSession session(show, {}, {}, kT0);
    ASSERT_TRUE(session.apply_preset(Feature::intensity, 1, kAll, kT0));
    EXPECT_EQ(programmer_dimmer(session, 0), 0.5f);
    EXPECT_EQ(programmer_dimmer(session, 1), 0.8f);
    EXPECT_EQ(programmer_dimmer(session, 2), 0.5f);
    EXPECT_EQ(session.stage().held(Source::programmer, 3), ParamSet{});  // the dimmer: not its type
    EXPECT_EQ(session.stage().held(Source::programmer, 0), param_bit(Param::Dimmer));
    // The programmer remembers where the values came from.
    ASSERT_EQ(session.programmer_presets().size(), 3u);
    EXPECT_EQ(session.programmer_presets()[1].presets[Feature::intensity], 1);

    const std::vector<CellRef> dimmer{{3}};
    EXPECT_EQ(session.apply_preset(Feature::intensity, 1, dimmer, kT0).error().message,
              "intensity preset 1 gives the selection nothing");
    EXPECT_EQ(session.apply_preset(Feature::position, 1, kAll, kT0).error().message, "no position preset 1");
}

TEST(Preset, AStagePointIsAimedAtAndStaysRightWhenTheFixtureIsReHung) {
    Show show = spots_and_a_dimmer();
    ShowSession session(show, {}, {}, kT0);
    // Position 1: every fixture at the point (0, 0, 0) on the floor.
    const glm::vec3 floor[] = {{0.0f, 0.0f, 0.0f}};
    ASSERT_TRUE(session.store_position_points(1, {}, floor, kT0));
    EXPECT_EQ(session.show().presets[0].point, glm::vec3(0.0f));
    const std::vector<CellRef> spots{{0}, {1}};
    ASSERT_TRUE(session.apply_preset(Feature::position, 1, spots, kT0));
    const auto expected = [&](std::size_t f) {
        const Fixture& fx = session.show().rig.fixtures[f];
        return *aim_at(fx, session.show().rig.types[fx.type], glm::vec3(0.0f), PanTilt{});
    };
    FixtureState s = session.stage().resolve(0, kT0);
    EXPECT_NEAR(s.pan_deg, 0.0f, 1e-4f);  // straight down
    EXPECT_NEAR(s.tilt_deg, 0.0f, 1e-4f);
    s = session.stage().resolve(1, kT0);
    EXPECT_EQ(s.pan_deg, expected(1).pan_deg);
    EXPECT_EQ(s.tilt_deg, expected(1).tilt_deg);
    EXPECT_NEAR(std::abs(s.tilt_deg), 21.8014f, 1e-3f);  // atan(2 / 5)
    ASSERT_TRUE(session.record(CueNumber::whole(1), {}, kT0, 0.0));
    const CueFixture& recorded = session.cues().list().cues[0].fixtures[0];
    EXPECT_EQ(recorded.presets[Feature::position], 1);

    // 101 re-hung 3 m upstage: cue 1 aims it at the point from there.
    const std::size_t first[] = {0};
    session.apply(*plan_move(session.show().rig, first, {0.0f, 3.0f, 0.0f}), kT0 + 1s);
    const CueFixture& moved = session.cues().list().cues[0].fixtures[0];
    EXPECT_EQ(moved.values.pan_deg, expected(0).pan_deg);
    EXPECT_EQ(moved.values.tilt_deg, expected(0).tilt_deg);
    EXPECT_NEAR(std::abs(moved.values.tilt_deg), 30.9638f, 1e-3f);                // atan(3 / 5)
    EXPECT_NEAR(std::fmod(std::abs(moved.values.pan_deg), 180.0f), 0.0f, 1e-3f);  // along Y: no pan
}

TEST(Preset, RecordStoresTheReferenceUnlessTheValuesChangedSince) {
    Show show = spots_and_a_dimmer();
    show.presets = {intensity_1()};
    ShowSession session(show, {}, {}, kT0);
    ASSERT_TRUE(session.apply_preset(Feature::intensity, 1, kAll, kT0));
    FixtureState own;
    own.dimmer = 0.25f;
    session.stage().set(Source::programmer, 2, param_bit(Param::Dimmer), own, kT0);  // 103 by hand
    ASSERT_TRUE(session.record(std::nullopt, {}, kT0, 0.0));
    const std::vector<CueFixture>& cue = session.cues().list().cues[0].fixtures;
    ASSERT_EQ(cue.size(), 3u);
    EXPECT_EQ(cue[0].presets[Feature::intensity], 1);
    EXPECT_EQ(cue[1].presets[Feature::intensity], 1);
    EXPECT_EQ(cue[2].presets[Feature::intensity], std::nullopt);
    EXPECT_EQ(cue[2].values.dimmer, 0.25f);
    EXPECT_TRUE(session.programmer_presets().empty());  // record released the programmer

    // Update: 101 takes its values by hand, so the cue's reference for it goes.
    own.dimmer = 0.75f;
    session.stage().set(Source::programmer, 0, param_bit(Param::Dimmer), own, kT0);
    ASSERT_TRUE(session.update(0, kT0));
    EXPECT_EQ(session.cues().list().cues[0].fixtures[0].presets[Feature::intensity], std::nullopt);
    EXPECT_EQ(session.cues().list().cues[0].fixtures[0].values.dimmer, 0.75f);
}

TEST(Preset, StoredFromTheProgrammerPerFixtureOrPerTypeAndMerged) {
    ShowSession session(spots_and_a_dimmer(), {}, {}, kT0);
    FixtureState red;
    red.color = {1.0f, 0.0f, 0.0f};
    FixtureState blue;
    blue.color = {0.0f, 0.0f, 1.0f};
    session.stage().set(Source::programmer, 0, param_bit(Param::Color), red, kT0);
    session.stage().set(Source::programmer, 1, param_bit(Param::Color), blue, kT0);
    const std::vector<CellRef> first_two{{0}, {1}};
    EXPECT_EQ(session.store_preset(Feature::position, 2, first_two, kT0).error().message,
              "the programmer holds no position values for the selection");
    ASSERT_TRUE(session.store_preset(Feature::color, 2, first_two, kT0));
    ASSERT_EQ(session.show().presets.size(), 1u);
    const Preset& two = session.show().presets[0];
    ASSERT_EQ(two.fixtures.size(), 2u);
    EXPECT_EQ(two.fixtures[0].fixture, 0u);
    EXPECT_EQ(two.fixtures[0].value.params, param_bit(Param::Color));
    EXPECT_EQ(two.fixtures[0].value.values.color, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(two.fixtures[1].value.values.color, glm::vec3(0.0f, 0.0f, 1.0f));
    // The programmer's values are the preset's now: record refers to it.
    ASSERT_TRUE(session.record(std::nullopt, {}, kT0, 0.0));
    EXPECT_EQ(session.cues().list().cues[0].fixtures[1].presets[Feature::color], 2);

    // Per type, merged: the spots' type takes the first selected spot's colour; 101 and 102 keep theirs.
    session.stage().set(Source::programmer, 2, param_bit(Param::Color), blue, kT0);
    const std::vector<CellRef> third{{2}};
    ASSERT_TRUE(session.store_preset(Feature::color, 2, third, kT0, {.per_type = true}));
    const Preset& merged = session.show().presets[0];
    EXPECT_EQ(merged.fixtures.size(), 2u);
    ASSERT_EQ(merged.types.size(), 1u);
    EXPECT_EQ(merged.types[0].type, 0u);
    EXPECT_EQ(merged.types[0].value.values.color, glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST(Preset, EditingAPresetChangesTheStillsOfEveryCueThatRefersToItAndOfNoOther) {
    Show show = spots_and_a_dimmer();
    show.presets = {intensity_1()};
    // Cue 1 and cue 3 take intensity 1 on 101; cue 2 gives 101 30 % by value.
    CueList list;
    list.mode = CueMode::tracking;
    for (int n : {1, 2, 3}) {
        Cue cue;
        cue.number = CueNumber::whole(n);
        cue.timing = {0.0, 0.0};
        CueFixture f{0, {}, {}};
        if (n == 2) {
            f.params = param_bit(Param::Dimmer);
            f.values.dimmer = 0.3f;
        } else {
            f.presets[Feature::intensity] = 1;
        }
        cue.fixtures = {f};
        list.cues.push_back(cue);
    }
    ShowSession session(show, list, {}, kT0);
    EXPECT_EQ(session.cues().list().cues[0].fixtures[0].values.dimmer, 0.5f);  // resolved on opening
    std::vector<StillState> before;
    for (std::size_t c = 0; c < 3; ++c) before.push_back(still_state(session.show(), session.cues().list(), c));
    EXPECT_EQ(before[0].states[0].dimmer, 0.5f);
    EXPECT_EQ(before[1].states[0].dimmer, 0.3f);

    Preset edited = intensity_1();
    edited.types[0].value.values.dimmer = 0.9f;
    ASSERT_TRUE(session.set_preset(edited, kT0 + 1s));
    EXPECT_FALSE(session.cues().autosave().dirty());  // the cue file names the preset, not its values
    std::vector<StillState> after;
    for (std::size_t c = 0; c < 3; ++c) after.push_back(still_state(session.show(), session.cues().list(), c));
    EXPECT_EQ(after[0].states[0].dimmer, 0.9f);
    EXPECT_NE(after[0].spots, before[0].spots);
    EXPECT_EQ(after[1].states, before[1].states);
    EXPECT_EQ(after[1].spots, before[1].spots);
    EXPECT_EQ(after[2].states[0].dimmer, 0.9f);
    EXPECT_NE(after[2].spots, before[2].spots);

    // Undo brings the preset and the cues' values back.
    session.commit(kT0 + 2s);
    session.undo(kT0 + 3s);
    EXPECT_EQ(session.cues().list().cues[2].fixtures[0].values.dimmer, 0.5f);

    // Deleting the preset leaves the cues as they look, by value.
    ASSERT_TRUE(session.delete_preset(Feature::intensity, 1, kT0 + 4s));
    const CueFixture& kept = session.cues().list().cues[0].fixtures[0];
    EXPECT_EQ(kept.presets, PresetRefs{});
    EXPECT_EQ(kept.params, param_bit(Param::Dimmer));
    EXPECT_EQ(kept.values.dimmer, 0.5f);
    EXPECT_TRUE(session.cues().autosave().dirty());
}

TEST(Preset, APresetOutOfItsTypesRangesIsRefused) {
    ShowSession session(spots_and_a_dimmer(), {}, {}, kT0);
    Preset p{.feature = Feature::position, .number = 3};
    PresetValue pan{.params = param_bit(Param::Pan)};
    pan.values.pan_deg = 400.0f;
    p.fixtures = {{0, pan}};
    EXPECT_EQ(session.set_preset(p, kT0).error().message,
              "position preset 3: fixture 101: Pan 400 is out of range [-270, 270]");
    p.fixtures = {{0, dimmer_at(1.0f)}};
    EXPECT_EQ(session.set_preset(p, kT0).error().message,
              "position preset 3: fixture 101: Dimmer is not a position attribute");
    EXPECT_TRUE(session.show().presets.empty());
}

}  // namespace
}  // namespace previs
