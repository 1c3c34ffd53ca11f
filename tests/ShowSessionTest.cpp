// The show session on a literal clock with literal inputs: an edit and its answer, the cue list and
// the programmer following it, an undo across an import, a refused import, a recovery, the
// autosaves five seconds after a change (and a failed one tried again later), a save, the frame.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "previs/core/show_session.hpp"
#include "rig_builders.hpp"

namespace previs {
namespace {

using namespace std::chrono_literals;
using test::dimmer_type;
using test::fixture;

const ShowSession::Time kT0 = ShowSession::Time{} + 1000s;

// Two one-channel dimmers, 101 and 102, at universe 1 addresses 1 and 2, each at its home look.
Show two_dimmers() {
    Show show;
    show.rig.types = {dimmer_type()};
    show.rig.fixtures = {fixture(101, "Dimmer 1", "1ch", 1, 1), fixture(102, "Dimmer 2", "1ch", 1, 2)};
    show.type_refs = {{"dimmer", "dimmer.json"}};
    show.fixture_states.resize(2);
    return show;
}

// Cue 1: 102 at full, cut (fade 0).
CueList one_cue() {
    CueList list;
    Cue cue;
    cue.number = CueNumber::whole(1);
    cue.timing = {0.0, 0.0};
    FixtureState full;
    full.dimmer = 1.0f;
    cue.fixtures = {{1, param_bit(Param::Dimmer), full}};
    list.cues.push_back(cue);
    return list;
}

// A store that keeps what was written, and can be made to fail.
struct MemoryStore : SessionStore {
    std::vector<std::string> writes;  // "show", "show autosave", "cues", "cues autosave"
    std::optional<Show> show, show_autosave;
    std::optional<CueList> cues, cues_autosave;
    bool fail = false;

    // Writes `value` into `into` unless the store fails.
    template <class T>
    Result<void> write(const std::string& what, std::optional<T>& into, const T& value) {
        if (fail) return previs::fail(what + ": disk full");
        writes.push_back(what);
        into = value;
        return {};
    }
    Result<void> save_show(const Show& s) override { return write("show", show, s); }
    Result<void> autosave_show(const Show& s) override { return write("show autosave", show_autosave, s); }
    Result<void> save_cues(const CueList& c, const Rig&) override { return write("cues", cues, c); }
    Result<void> autosave_cues(const CueList& c, const Rig&) override {
        return write("cues autosave", cues_autosave, c);
    }
};

std::vector<int> numbers(const Show& show) {
    std::vector<int> n;
    for (const Fixture& f : show.rig.fixtures) n.push_back(f.number);
    return n;
}

TEST(ShowSession, AnEditAnswersWhatChangedAndEverythingFollows) {
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    // The programmer holds 101; deleting 101 leaves 102 (index 0 now) with its cue value.
    FixtureState half;
    half.dimmer = 0.5f;
    session.stage().set(Source::programmer, 0, param_bit(Param::Dimmer), half, kT0);
    const std::size_t first[] = {0};
    const SessionChange change = session.apply(plan_delete(session.show().rig, first), kT0 + 1s);
    EXPECT_TRUE(change.rig);
    EXPECT_EQ(change.previous, (FixtureMapping{1}));
    EXPECT_FALSE(change.renumbered);
    EXPECT_FALSE(change.reload());
    EXPECT_EQ(numbers(session.show()), std::vector<int>{102});
    EXPECT_EQ(session.cues().list().cues[0].fixtures[0].fixture, 0u);
    EXPECT_EQ(session.stage().size(), 1u);
    EXPECT_EQ(session.stage().held(Source::programmer, 0), ParamSet{});
    EXPECT_TRUE(session.show_clock().dirty());
    // Selections follow: 102 selected stays selected; nothing new.
    EXPECT_EQ(follow_selection({false, true}, change), std::vector<bool>{true});

    // The frame of the edited show: GO plays cue 1 on 102.
    const PlaybackPress go[] = {PlaybackPress::go};
    const Frame frame = session.frame({.presses = go, .time_s = 10.0, .now = kT0 + 2s, .instant = true});
    ASSERT_EQ(frame.spots.size(), 1u);
    EXPECT_EQ(frame.playback.current, 0u);
    EXPECT_EQ(frame.states[0].dimmer, 1.0f);
}

TEST(ShowSession, ARenumberingAutosavesTheCueListAtOnce) {
    MemoryStore store;
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    const std::size_t second[] = {1};
    const auto edit = plan_patch(session.show().rig, second, {.number = 201});
    ASSERT_TRUE(edit) << edit.error().message;
    const SessionChange change = session.apply(*edit, kT0);
    EXPECT_TRUE(change.renumbered);
    ASSERT_TRUE(session.autosave(store, kT0));
    EXPECT_EQ(store.writes, std::vector<std::string>{"cues autosave"});  // the show's waits 5 s
    ASSERT_TRUE(session.autosave(store, kT0 + 4999ms));
    EXPECT_EQ(store.writes.size(), 1u);
    ASSERT_TRUE(session.autosave(store, kT0 + 5s));
    EXPECT_EQ(store.writes, (std::vector<std::string>{"cues autosave", "show autosave"}));
    EXPECT_EQ(numbers(*store.show_autosave), (std::vector<int>{101, 201}));
    ASSERT_TRUE(session.autosave(store, kT0 + 60s));  // written once
    EXPECT_EQ(store.writes.size(), 2u);
}

TEST(ShowSession, UndoAcrossAnImportAndRedo) {
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    Show imported = session.show();
    imported.rig.fixtures.push_back(fixture(301, "Imported", "1ch", 2, 1));
    imported.fixture_states.emplace_back();
    imported.venue.objects.emplace_back();
    const auto change = session.import(imported, kT0 + 1s);
    ASSERT_TRUE(change) << change.error().message;
    EXPECT_EQ(change->previous, (FixtureMapping{0, 1, std::nullopt}));
    EXPECT_TRUE(change->venue);
    EXPECT_TRUE(change->reload());
    EXPECT_EQ(follow_selection({true, false}, *change), (std::vector<bool>{true, false, true}));
    session.commit(kT0 + 2s);
    EXPECT_EQ(session.history().undo_steps(), 1u);

    const SessionChange undone = session.undo(kT0 + 3s);
    EXPECT_EQ(numbers(session.show()), (std::vector<int>{101, 102}));
    EXPECT_EQ(undone.previous, (FixtureMapping{0, 1}));
    EXPECT_EQ(session.stage().size(), 2u);
    EXPECT_EQ(session.cues().list().cues[0].fixtures[0].fixture, 1u);
    const SessionChange redone = session.redo(kT0 + 4s);
    EXPECT_EQ(numbers(session.show()), (std::vector<int>{101, 102, 301}));
    EXPECT_EQ(redone.previous, (FixtureMapping{0, 1, std::nullopt}));
    // Nothing more to redo: no change.
    EXPECT_FALSE(session.redo(kT0 + 5s).rig);
}

// A stub type swapped for a library type of the same channel count: the patch, number and name
// stay, the lens moves with the new body under the same mount point; one undo brings the stub back.
TEST(ShowSession, ATypeSwapKeepsThePatchAndTheMountPointAndUndoes) {
    Show show = two_dimmers();
    show.rig.types[0].body_size = {0.4f, 0.3f, 0.5f};
    show.rig.fixtures[0].position = {1.0f, 2.0f, 5.75f};  // a 0.5 m body, its lens halfway: mounted at z = 6
    FixtureType par = test::make_type("Par (a test type)", {{"3ch", 3}, {"Dimmer", 1}});
    par.body_size = {0.3f, 0.3f, 0.25f};
    show.rig.types.push_back(par);
    show.type_refs.push_back({"par", "par.gdtf"});
    ShowSession session(show, one_cue(), {}, kT0);
    const std::size_t first[] = {0};
    const auto edit = plan_swap_type(session.show().rig, first, 1);
    ASSERT_TRUE(edit) << edit.error().message;
    const SessionChange change = session.apply(*edit, kT0 + 1s);
    EXPECT_TRUE(change.rig);
    EXPECT_EQ(change.previous, (FixtureMapping{std::nullopt, 1}));
    const Fixture& swapped = session.show().rig.fixtures[0];
    EXPECT_EQ(swapped.type, 1u);
    EXPECT_EQ(swapped.mode, "Dimmer");
    EXPECT_EQ(swapped.number, 101);
    EXPECT_EQ(swapped.name, "Dimmer 1");
    EXPECT_EQ(swapped.universe, 1);
    EXPECT_EQ(swapped.address, 1);
    EXPECT_EQ(swapped.position, glm::vec3(1.0f, 2.0f, 5.875f));  // 6 less half the par's 0.25 m
    EXPECT_EQ(session.show().rig.fixtures[1], two_dimmers().rig.fixtures[1]);
    session.commit(kT0 + 2s);

    session.undo(kT0 + 3s);
    EXPECT_EQ(session.show().rig.fixtures, show.rig.fixtures);

    // A type without a mode of the fixture's one slot is refused, naming its modes.
    Rig rig = session.show().rig;
    rig.types.push_back(test::make_type("Wash", {{"13ch", 13}, {"16ch", 16}}));
    const auto refused = plan_swap_type(rig, first, 2);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message,
              "fixture 101 \"Dimmer 1\": \"Wash\" has no mode of 1 slot (its modes: \"13ch\" 13, \"16ch\" 16)");
}

TEST(ShowSession, AnImportThatDoesNotKeepTheRigIsRefused) {
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    Show other = session.show();
    other.rig.fixtures[0].number = 111;  // not this show's rig with fixtures added
    const auto refused = session.import(other, kT0);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message,
              "import: the imported show does not keep this show's rig (it must only add fixtures)");
    EXPECT_EQ(numbers(session.show()), (std::vector<int>{101, 102}));
    EXPECT_FALSE(session.show_clock().dirty());
}

TEST(ShowSession, ARecoveryStartsOverWithTheAutosavedShow) {
    MemoryStore store;
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    session.stage().set(Source::programmer, 0, param_bit(Param::Dimmer), FixtureState{}, kT0);
    Show recovered = two_dimmers();
    recovered.rig.fixtures.pop_back();
    recovered.fixture_states.pop_back();
    const SessionChange change = session.recover(recovered, CueList{}, kT0 + 1s);
    EXPECT_TRUE(change.reopened);
    EXPECT_TRUE(change.reload());
    EXPECT_EQ(follow_selection({true, true}, change), std::vector<bool>{false});
    EXPECT_EQ(numbers(session.show()), std::vector<int>{101});
    EXPECT_EQ(session.stage().size(), 1u);
    EXPECT_EQ(session.stage().held(Source::programmer, 0), ParamSet{});
    EXPECT_TRUE(session.cues().list().cues.empty());
    EXPECT_EQ(session.history().undo_steps(), 0u);
    // Unsaved, but the autosave holds it already: nothing is written until it changes again.
    EXPECT_TRUE(session.show_clock().dirty());
    ASSERT_TRUE(session.autosave(store, kT0 + 60s, true));
    EXPECT_TRUE(store.writes.empty());
}

TEST(ShowSession, AFailedAutosaveIsTriedAgainLaterAndASaveCleans) {
    MemoryStore store;
    ShowSession session(two_dimmers(), one_cue(), {}, kT0);
    session.show_changed(kT0);
    store.fail = true;
    const auto failed = session.autosave(store, kT0 + 5s);
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().message, "show autosave: disk full");
    store.fail = false;
    ASSERT_TRUE(session.autosave(store, kT0 + 9s));  // not every frame: 5 s after the failure
    EXPECT_TRUE(store.writes.empty());
    ASSERT_TRUE(session.autosave(store, kT0 + 10s));
    EXPECT_EQ(store.writes, std::vector<std::string>{"show autosave"});
    ASSERT_TRUE(session.save_show(store));
    ASSERT_TRUE(session.save_cues(store));
    EXPECT_FALSE(session.show_clock().dirty());
    EXPECT_FALSE(session.cues().autosave().dirty());
    EXPECT_EQ(store.writes, (std::vector<std::string>{"show autosave", "show", "cues"}));
    // A failed save keeps the changes.
    session.show_changed(kT0 + 20s);
    store.fail = true;
    EXPECT_FALSE(session.save_show(store));
    EXPECT_TRUE(session.show_clock().dirty());
}

}  // namespace
}  // namespace previs
