// Undo and redo: the bounded History of snapshots, and sequences of edits of the rig, the
// programmer and the cue list undone and redone back to exactly the states they passed through.
#include <gtest/gtest.h>

#include <chrono>

#include "previs/core/cue_edit.hpp"
#include "previs/core/history.hpp"
#include "previs/core/show_document.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;

TEST(History, UndoAndRedoStepThroughTheCommittedStates) {
    History<int> h(0);
    EXPECT_FALSE(h.undo());
    EXPECT_TRUE(h.commit(1));
    EXPECT_TRUE(h.commit(2));
    EXPECT_FALSE(h.commit(2));  // nothing changed: no step
    EXPECT_TRUE(h.commit(3));
    EXPECT_EQ(h.undo_steps(), 3u);
    EXPECT_EQ(h.undo(), 2);
    EXPECT_EQ(h.undo(), 1);
    EXPECT_EQ(h.undo(), 0);
    EXPECT_EQ(h.undo(), std::nullopt);
    EXPECT_EQ(h.current(), 0);
    EXPECT_EQ(h.redo(), 1);
    EXPECT_EQ(h.redo(), 2);
    EXPECT_EQ(h.redo(), 3);
    EXPECT_EQ(h.redo(), std::nullopt);
    EXPECT_EQ(h.current(), 3);
}

TEST(History, TheBoundDropsTheOldest) {
    History<int> h(0, 3);
    for (int v = 1; v <= 5; ++v) h.commit(v);
    EXPECT_EQ(h.undo_steps(), 3u);
    EXPECT_EQ(h.undo(), 4);
    EXPECT_EQ(h.undo(), 3);
    EXPECT_EQ(h.undo(), 2);
    EXPECT_EQ(h.undo(), std::nullopt);  // 1 and 0 were dropped
    EXPECT_EQ(h.redo_steps(), 3u);
}

TEST(History, AnEditAfterUndoClearsRedo) {
    History<int> h(0);
    h.commit(1);
    h.commit(2);
    EXPECT_EQ(h.undo(), 1);
    EXPECT_EQ(h.redo_steps(), 1u);
    EXPECT_TRUE(h.commit(5));
    EXPECT_EQ(h.redo_steps(), 0u);
    EXPECT_EQ(h.redo(), std::nullopt);
    EXPECT_EQ(h.undo(), 1);
    EXPECT_EQ(h.undo(), 0);
}

FixtureType spot_type() {
    FixtureType t;
    t.name = "Spot";
    DmxMode m;
    m.name = "Basic";
    m.footprint = 16;
    t.modes.push_back(m);
    return t;
}

// A show, its cue list and its stage, edited as the window edits them.
struct Session {
    Show show;
    CueList cues;
    Stage stage{{}};
    Stage::Time now = Stage::Time{} + 10s;

    Session() {
        show.rig.types.push_back(spot_type());
        show.type_refs.push_back({"spot", "spot.json"});
        const auto two = plan_add(show.rig, {.type = 0, .count = 2, .first_number = 101});
        apply_rig_edit(show, *two);
        stage = Stage(show.fixture_states);
    }
    ShowDocument document() const { return capture(show, cues, stage, now); }

    // A rig edit: the show, the cue list and the programmer follow the fixtures.
    void edit_rig(const Result<RigEdit>& edit) {
        ASSERT_TRUE(edit) << edit.error().message;
        std::vector<CueFixture> programmer = document().programmer;
        const FixtureMapping previous = apply_rig_edit(show, *edit);
        remap_cue_fixtures(cues, previous);
        remap_cue_fixtures(programmer, previous);
        stage = Stage(show.fixture_states);
        hold_programmer(stage, programmer, now);
    }
    void set_dimmer(std::size_t fixture, float dimmer) {
        FixtureState s = stage.resolve(fixture, now);
        s.dimmer = dimmer;
        stage.set(Source::programmer, fixture, param_bit(Param::Dimmer), s, now);
    }
    void record(int cue) {
        ASSERT_TRUE(
            record_cue(cues, CueNumber::whole(cue), held_values(stage, Source::programmer, now), show.fixture_states));
        stage.release(Source::programmer);
    }
    void restore_document(const ShowDocument& d) {
        restore(d, show, cues);
        stage = Stage(show.fixture_states);
        hold_programmer(stage, d.programmer, now);
    }
};

TEST(History, EditsOfTheRigTheProgrammerAndTheCuesUndoAndRedoExactly) {
    Session s;
    History<ShowDocument> history(s.document());
    std::vector<ShowDocument> states{s.document()};
    const auto commit = [&] {
        EXPECT_TRUE(history.commit(s.document()));
        states.push_back(s.document());
    };
    s.set_dimmer(0, 0.5f);
    s.set_dimmer(1, 0.25f);
    commit();
    s.record(1);
    commit();
    s.edit_rig(plan_add(s.show.rig, {.type = 0, .count = 2}));
    s.set_dimmer(3, 1.0f);
    commit();
    const std::vector<std::size_t> third{2};
    s.edit_rig(plan_patch(s.show.rig, third, {.universe = 2, .number = 301, .name = "Side"}));
    commit();
    const std::vector<std::size_t> first{0};
    s.edit_rig(plan_delete(s.show.rig, first));  // in cue 1: its values go with it
    commit();
    ASSERT_EQ(s.cues.cues[0].fixtures.size(), 1u);
    EXPECT_EQ(s.cues.cues[0].fixtures[0].fixture, 0u);  // 102, now the first
    ASSERT_EQ(s.document().programmer.size(), 1u);
    EXPECT_EQ(s.document().programmer[0].fixture, 2u);  // 104's dimmer at 1, now the third
    EXPECT_EQ(s.document().programmer[0].values.dimmer, 1.0f);

    // Back through every state, then forward again, each exactly as it was.
    for (std::size_t k = states.size() - 1; k-- > 0;) {
        const auto d = history.undo();
        ASSERT_TRUE(d);
        s.restore_document(*d);
        EXPECT_EQ(s.document(), states[k]) << "undo to state " << k;
        EXPECT_EQ(s.show.rig, states[k].rig);
        EXPECT_EQ(s.stage.size(), s.show.rig.fixtures.size());
    }
    EXPECT_FALSE(history.undo());
    EXPECT_EQ(s.show.rig.fixtures.size(), 2u);
    EXPECT_TRUE(s.cues.cues.empty());
    for (std::size_t k = 1; k < states.size(); ++k) {
        const auto d = history.redo();
        ASSERT_TRUE(d);
        s.restore_document(*d);
        EXPECT_EQ(s.document(), states[k]) << "redo to state " << k;
    }
    EXPECT_FALSE(history.redo());
}

TEST(History, CaptureKeepsOnlyWhatTheProgrammerHolds) {
    Session s;
    const ShowDocument before = s.document();
    // Another source changes what the stage shows, not the document.
    FixtureState lit;
    lit.dimmer = 1.0f;
    lit.pan_deg = 40.0f;
    s.stage.set(Source::network, 0, kAllParams, lit, s.now);
    EXPECT_EQ(s.document(), before);
    s.set_dimmer(0, 0.5f);
    const ShowDocument held = s.document();
    ASSERT_EQ(held.programmer.size(), 1u);
    EXPECT_EQ(held.programmer[0].params, param_bit(Param::Dimmer));
    FixtureState expected;
    expected.dimmer = 0.5f;  // pan 40 is the network's, not kept
    EXPECT_EQ(held.programmer[0].values, expected);
}

TEST(History, RestoreSaysWhereTheFixturesWere) {
    Session s;
    const ShowDocument two = s.document();
    s.edit_rig(plan_add(s.show.rig, {.type = 0, .count = 1}));
    const std::vector<std::size_t> first{0};
    s.edit_rig(plan_delete(s.show.rig, first));                                  // 102, 103
    EXPECT_EQ(restore(two, s.show, s.cues), (FixtureMapping{std::nullopt, 0}));  // 101 was gone
}

}  // namespace
}  // namespace previs
