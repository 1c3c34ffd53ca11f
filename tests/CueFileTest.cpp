// previs::io: cue files (the demo's cues, load -> save -> load of every parameter kind, every
// validation error with its exact message), atomic saves with a simulated interruption, autosave
// recovery, and the show file's reference to its cues. Needs no GL; files go to a fresh temp folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "previs/core/atmosphere.hpp"
#include "previs/core/playback.hpp"
#include "previs/core/show_session.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/session_files.hpp"
#include "previs/io/show_file.hpp"

#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";

using test::read_text;
using test::write_text;
using test::list_dir;

FixtureType builtin_type(const std::string& name) {
    auto type = io::load_fixture_type(io::builtin_profile_dir() / (name + ".json"), gobo_dir);
    EXPECT_TRUE(type) << type.error().message;
    return type ? *type : FixtureType{};
}

// Three heads, one of each built-in type: 101 a profile (two gobo wheels, prisms, zoom 5.5..55),
// 102 an LED spot (one gobo wheel, no prism), 201 a beam (tilt +-125).
Rig small_rig() {
    Rig rig;
    rig.types = {builtin_type("profile_1200"), builtin_type("spot_60"), builtin_type("beam_190")};
    rig.fixtures = {
        Fixture{101, "Profile", 0, "Extended", 1, 1, {-2, -1.5, 6}, {}},
        Fixture{102, "Spot", 1, "8-channel", 1, 40, {0, -1.5, 6}, {}},
        Fixture{201, "Beam", 2, "Standard", 1, 60, {2, 2.5, 6}, {}},
    };
    return rig;
}

CueNumber number(const char* text) {
    auto n = CueNumber::parse(text);
    EXPECT_TRUE(n) << text;
    return n.value_or(CueNumber{});
}

// Field by field, every parameter a cue records by same_param (which covers each of its fields).
void expect_same_list(const CueList& a, const CueList& b) {
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_EQ(a.move_in_black, b.move_in_black);
    EXPECT_EQ(a.back_fade_s, b.back_fade_s);
    ASSERT_EQ(a.cues.size(), b.cues.size());
    for (std::size_t c = 0; c < a.cues.size(); ++c) {
        const Cue &x = a.cues[c], &y = b.cues[c];
        SCOPED_TRACE("cue " + x.number.text());
        EXPECT_EQ(x.number, y.number);
        EXPECT_EQ(x.label, y.label);
        EXPECT_EQ(x.timing.fade_s, y.timing.fade_s);
        EXPECT_EQ(x.timing.delay_s, y.timing.delay_s);
        EXPECT_EQ(x.follow_s, y.follow_s);
        for (std::size_t g = 0; g < x.group_timing.size(); ++g) {
            ASSERT_EQ(x.group_timing[g].has_value(), y.group_timing[g].has_value()) << "group " << g;
            if (!x.group_timing[g]) continue;
            EXPECT_EQ(x.group_timing[g]->fade_s, y.group_timing[g]->fade_s) << "group " << g;
            EXPECT_EQ(x.group_timing[g]->delay_s, y.group_timing[g]->delay_s) << "group " << g;
        }
        ASSERT_EQ(x.fixtures.size(), y.fixtures.size());
        for (std::size_t f = 0; f < x.fixtures.size(); ++f) {
            EXPECT_EQ(x.fixtures[f].fixture, y.fixtures[f].fixture);
            EXPECT_EQ(x.fixtures[f].params, y.fixtures[f].params);
            for (std::size_t p = 0; p < kParamCount; ++p) {
                const Param param = static_cast<Param>(p);
                if (!x.fixtures[f].params.test(p)) continue;
                EXPECT_TRUE(same_param(param, x.fixtures[f].values, y.fixtures[f].values))
                    << "fixture index " << x.fixtures[f].fixture << " " << param_name(param);
            }
        }
    }
}

CueFixture record(std::size_t fixture, const FixtureState& values, std::initializer_list<Param> params) {
    CueFixture entry{fixture, {}, values};
    for (Param p : params) entry.params |= param_bit(p);
    return entry;
}

// A list using every parameter in each of its forms, every timing field and both list flags.
CueList every_kind(const Rig& rig) {
    CueList list;
    list.mode = CueMode::cue_only;
    list.move_in_black = true;
    list.back_fade_s = 2.5;

    Cue one;
    one.number = number("1");
    one.label = "open: \"quotes\", unicode \u00e9\u00e8";
    one.timing = {3.0, 0.5};
    one.group_timing[std::size_t(ParamGroup::position)] = Timing{2.0, 0.0};
    one.group_timing[std::size_t(ParamGroup::intensity)] = Timing{0.1, 1.25};
    FixtureState profile;
    profile.pan_deg = -12.3f;
    profile.tilt_deg = 45.6f;
    profile.zoom_deg = 20.5f;
    profile.dimmer = 0.2f;
    profile.color = {1.0f, 0.2f, 0.1f};  // mixed: the wheel open
    profile.gobos[0] = {2, 45.0f, 0.0f, 0.0f};
    profile.gobos[1] = {3, 0.0f, 0.0f, 2.5f};  // shaking
    profile.prism_slot = 1;
    profile.prism_rotation_deg = 0.0f;
    profile.prism_spin_rpm = -12.0f;
    profile.focus = 0.55f;
    profile.iris = 0.7f;
    profile.frost = 0.3f;
    profile.shutter = ShutterMode::strobe;
    profile.strobe_hz = 12.5f;
    one.fixtures.push_back(record(0, profile,
                                  {Param::Pan, Param::Tilt, Param::Zoom, Param::Dimmer, Param::Color, Param::Gobo1,
                                   Param::Gobo1Pos, Param::Gobo2, Param::Gobo2Pos, Param::Prism1, Param::Prism1Pos,
                                   Param::Focus1, Param::Iris, Param::Frost1, Param::Shutter1}));
    FixtureState spot;
    spot.color_slot = 3;  // the wheel's own colour
    spot.color = rig.types[1].color_wheel->slots[3].color;
    spot.gobos[0] = {5, 10.0f, 7.5f, 0.0f};  // spinning
    spot.shutter = ShutterMode::closed;
    one.fixtures.push_back(record(1, spot, {Param::Color, Param::Gobo1, Param::Gobo1Pos, Param::Shutter1}));
    list.cues.push_back(one);

    Cue half;
    half.number = number("1.5");
    half.timing = {0.0, 0.0};
    half.follow_s = 3.0;
    FixtureState profile2;
    profile2.color_slot = 2;  // the wheel with CMY on top
    profile2.color = rig.types[0].color_wheel->slots[2].color * glm::vec3(0.5f, 1.0f, 0.25f);
    profile2.prism_rotation_deg = 30.0f;  // indexed
    half.fixtures.push_back(record(0, profile2, {Param::Color, Param::Prism1Pos}));
    FixtureState beam;
    beam.tilt_deg = -125.0f;  // the range's end
    beam.shutter = ShutterMode::open;
    half.fixtures.push_back(record(2, beam, {Param::Tilt, Param::Shutter1}));
    list.cues.push_back(half);

    Cue empty;
    empty.number = number("12.125");
    empty.label = "nothing recorded";
    empty.timing = {0.1, 0.2};
    empty.group_timing[std::size_t(ParamGroup::color)] = Timing{5.0, 0.0};
    empty.group_timing[std::size_t(ParamGroup::beam)] = Timing{0.3, 0.7};
    list.cues.push_back(empty);
    return list;
}

class CueFileTest : public test::TempDirTest {
protected:
    CueFileTest() : TempDirTest("previs-cues-"), rig_(small_rig()) {}

    fs::path file() const { return dir() / "cues.json"; }
    std::string name() const { return file().string(); }

    // The error of loading `text` as the cue file.
    std::string load_error(const std::string& text) {
        write_text(file(), text);
        auto result = io::load_cues(file(), rig_);
        if (result) {
            ADD_FAILURE() << "loaded, expected an error:\n" << text;
            return {};
        }
        return result.error().message;
    }

    // The error of a version 1 list whose cues are `cues` (a JSON array body).
    std::string cues_error(const std::string& cues) { return load_error(R"({"version": 1, "cues": [)" + cues + "]}"); }

    // The error of one cue recording `values` (a JSON object) for fixture `fixture`.
    std::string value_error(const std::string& fixture, const std::string& values) {
        return cues_error(R"({"number": 1, "fixtures": {")" + fixture + R"(": )" + values + "}}");
    }

    CueList load_ok(const std::string& text) {
        write_text(file(), text);
        auto result = io::load_cues(file(), rig_);
        EXPECT_TRUE(result) << result.error().message;
        return result.value_or(CueList{});
    }

    Rig rig_;
};

// ---------------------------------------------------------------------------------------------
// The demo

TEST(DemoCues, TheShowNamesThemAndTheyLoad) {
    auto show = io::load_show(source_dir / "venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->cues, source_dir / "venues/demo/cues.json");
    auto cues = io::load_cues(show->cues, show->rig);
    ASSERT_TRUE(cues) << cues.error().message;

    EXPECT_GE(cues->cues.size(), 8u);
    EXPECT_EQ(cues->mode, CueMode::tracking);
    bool follow = false, prism = false, group_times = false, strobe = false, rotating_gobo = false;
    for (const Cue& cue : cues->cues) {
        follow |= cue.follow_s.has_value();
        for (const auto& t : cue.group_timing) group_times |= t.has_value();
        for (const CueFixture& f : cue.fixtures) {
            prism |= f.params.test(std::size_t(Param::Prism1)) && f.values.prism_slot > 0;
            strobe |= f.params.test(std::size_t(Param::Shutter1)) && f.values.shutter == ShutterMode::strobe;
            rotating_gobo |= f.params.test(std::size_t(Param::Gobo1Pos)) && f.values.gobos[0].spin_rpm != 0.0f;
        }
    }
    EXPECT_TRUE(follow);
    EXPECT_TRUE(prism);
    EXPECT_TRUE(group_times);
    EXPECT_TRUE(strobe);
    EXPECT_TRUE(rotating_gobo);

    // The first cue is a preset for the whole rig; the last, the blackout, takes every light of
    // the show to dimmer 0 and leaves the hazer (the rig's last fixture) as it was.
    EXPECT_EQ(cues->cues.front().fixtures.size(), show->rig.fixtures.size());
    EXPECT_EQ(cues->cues.back().label, "blackout");
    EXPECT_EQ(cues->cues.back().fixtures.size(), show->rig.fixtures.size() - 1);
    for (const CueFixture& f : cues->cues.back().fixtures) {
        EXPECT_NE(show->rig.fixtures[f.fixture].number, 301);
        EXPECT_TRUE(f.params.test(std::size_t(Param::Dimmer)));
        EXPECT_EQ(f.values.dimmer, 0.0f);
    }
}

// The hazer (301) is off in the preset and runs from the prism look on: through the beams up the
// cyc and on through the blackout, as a hazer keeps running in one.
TEST(DemoCues, TheHazerRunsFromThePrismLookThroughTheBlackout) {
    auto show = io::load_show(source_dir / "venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    auto cues = io::load_cues(show->cues, show->rig);
    ASSERT_TRUE(cues) << cues.error().message;
    const auto hazer = std::find_if(show->rig.fixtures.begin(), show->rig.fixtures.end(),
                                    [](const Fixture& f) { return f.number == 301; });
    ASSERT_NE(hazer, show->rig.fixtures.end());
    const std::size_t h = std::size_t(hazer - show->rig.fixtures.begin());
    const auto haze_in = [&](const char* cue) {
        const auto k = cues->find(number(cue));
        EXPECT_TRUE(k) << cue;
        const Look look = cue_look(*cues, k.value_or(0), show->fixture_states);
        EXPECT_TRUE(look.params[h].test(std::size_t(Param::Haze1))) << cue;
        std::vector<FixtureState> states = look.values;
        return frame_atmosphere(*show, states).haze_percent;
    };
    EXPECT_EQ(haze_in("1"), 10.0f) << "the show's light haze alone";
    EXPECT_EQ(haze_in("3"), 10.0f);
    // 10 + 40 x 0.6 x (0.5 + 0.5 x 0.5)
    for (const char* cue : {"4", "5", "6", "7", "7.5", "8"}) EXPECT_FLOAT_EQ(haze_in(cue), 28.0f) << cue;
}


// ---------------------------------------------------------------------------------------------
// Load -> save -> load

TEST_F(CueFileTest, DemoCuesSaveAndLoadAsTheSameList) {
    auto show = io::load_show(source_dir / "venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    auto cues = io::load_cues(show->cues, show->rig);
    ASSERT_TRUE(cues) << cues.error().message;
    auto saved = io::save_cues(file(), *cues, show->rig);
    ASSERT_TRUE(saved) << saved.error().message;
    auto back = io::load_cues(file(), show->rig);
    ASSERT_TRUE(back) << back.error().message;
    expect_same_list(*cues, *back);
}

TEST_F(CueFileTest, EveryParameterKindSurvivesSaveAndLoad) {
    const CueList list = every_kind(rig_);
    auto saved = io::save_cues(file(), list, rig_);
    ASSERT_TRUE(saved) << saved.error().message;
    auto back = io::load_cues(file(), rig_);
    ASSERT_TRUE(back) << back.error().message << "\n" << read_text(file());
    expect_same_list(list, *back);
    // And the text is stable: saving what was loaded writes the same bytes.
    EXPECT_EQ(io::cues_to_json(*back, rig_), read_text(file()));
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
}

TEST_F(CueFileTest, SavedFormat) {
    const std::string text = io::cues_to_json(every_kind(rig_), rig_);
    // Numbers as strings, floats by their shortest form, slots by index, forms by what they hold.
    for (const char* expected :
         {R"("version": 1)", R"("mode": "cue_only")", R"("move_in_black": true)", R"("back_fade": 2.5)",
          R"({"number": "1", "label": "open: \"quotes\", unicode )", R"("number": "1.5")", R"("number": "12.125")",
          R"("fade": 3, "delay": 0.5,)", R"("follow": 3)",
          R"("times": {"position": {"fade": 2, "delay": 0}, "intensity": {"fade": 0.1, "delay": 1.25}})",
          R"("times": {"color": {"fade": 5, "delay": 0}, "beam": {"fade": 0.3, "delay": 0.7}})",
          R"("101": {"Pan": -12.3, "Tilt": 45.6, "Zoom": 20.5, "Dimmer": 0.2, "Color": [1, 0.2, 0.1], "Gobo1": 2, )"
          R"("Gobo1Pos": 45, "Gobo2": {"slot": 3, "shake": 2.5}, "Gobo2Pos": 0, "Prism1": 1, )"
          R"("Prism1Pos": {"rotation": 0, "spin": -12}, "Focus1": 0.55, "Iris": 0.7, "Frost1": 0.3, )"
          R"("Shutter1": {"strobe": 12.5}})",
          R"("102": {"Color": {"wheel": 3}, "Gobo1": 5, "Gobo1Pos": {"rotation": 10, "spin": 7.5}, )"
          R"("Shutter1": "closed"})",
          R"("Color": {"wheel": 2, "filter": [)", R"("Prism1Pos": 30})", R"("201": {"Tilt": -125, "Shutter1": "open"})",
          R"("fixtures": {}})"})
        EXPECT_NE(text.find(expected), std::string::npos) << expected << "\nin\n" << text;
}

// A hazer's output and fan, read, written and read back; refused for a light and out of range.
TEST_F(CueFileTest, HazerOutputAndFan) {
    rig_.types.push_back(builtin_type("hazer"));
    rig_.fixtures.push_back(Fixture{301, "Hazer", 3, "3-channel", 2, 301, {-4.5, 3.5, 0.15}, {}});
    const CueList list = load_ok(R"({"version": 1, "cues": [{"number": 1, "fixtures": {
        "301": {"Haze1": 0.6, "Fan1": 0.5}}}, {"number": 2, "fixtures": {"301": {"Fan1": 0}}}]})");
    ASSERT_EQ(list.cues.size(), 2u);
    ASSERT_EQ(list.cues[0].fixtures.size(), 1u);
    const CueFixture& entry = list.cues[0].fixtures[0];
    EXPECT_EQ(entry.fixture, 3u);
    EXPECT_EQ(entry.params, param_bit(Param::Haze1) | param_bit(Param::Fan1));
    EXPECT_EQ(entry.values.haze_output, 0.6f);
    EXPECT_EQ(entry.values.fan, 0.5f);
    EXPECT_EQ(list.cues[1].fixtures[0].params, param_bit(Param::Fan1));

    const std::string text = io::cues_to_json(list, rig_);
    EXPECT_NE(text.find(R"("301": {"Haze1": 0.6, "Fan1": 0.5})"), std::string::npos) << text;
    EXPECT_NE(text.find(R"("301": {"Fan1": 0})"), std::string::npos) << text;
    ASSERT_TRUE(io::save_cues(file(), list, rig_));
    auto back = io::load_cues(file(), rig_);
    ASSERT_TRUE(back) << back.error().message;
    expect_same_list(list, *back);

    EXPECT_EQ(value_error("101", R"({"Haze1": 0.5})"),
              name() + ": cues[0].fixtures.101.Haze1: fixture 101 is not a hazer");
    EXPECT_EQ(value_error("102", R"({"Fan1": 0})"), name() + ": cues[0].fixtures.102.Fan1: fixture 102 is not a hazer");
    EXPECT_EQ(value_error("301", R"({"Fan1": 2})"), name() + ": cues[0].fixtures.301.Fan1: 2 is out of range [0, 1]");
    EXPECT_EQ(value_error("301", R"({"Haze1": -0.1})"),
              name() + ": cues[0].fixtures.301.Haze1: -0.1 is out of range [0, 1]");
    EXPECT_EQ(value_error("301", R"({"Haze1": "on"})"),
              name() + ": cues[0].fixtures.301.Haze1: expected a number, got \"on\"");
}

// A fixture's cells are keyed "N.k": each a level and a colour. Cells and fields a cue leaves out
// carry what the last cue naming one of the fixture's cells gave them (tracking), else are dark.
TEST_F(CueFileTest, CellsAreKeyedByFixtureDotCell) {
    FixtureType bar = builtin_type("led_par");
    bar.name = "Bar";
    bar.cells.resize(3);
    rig_.types.push_back(bar);
    rig_.fixtures.push_back(Fixture{301, "Bar", 3, bar.modes[0].name, 2, 1, {0, 0, 6}, {}});
    const CueList list = load_ok(R"({"version": 1, "cues": [
        {"number": 1, "fixtures": {"301": {"Dimmer": 1}, "301.2": {"Dimmer": 0.5, "Color": [1, 0, 0]}}},
        {"number": 2, "fixtures": {"301.3": {"Color": [0, 0, 1]}}}]})");
    ASSERT_EQ(list.cues.size(), 2u);
    ASSERT_EQ(list.cues[0].fixtures.size(), 1u);
    const CueFixture& one = list.cues[0].fixtures[0];
    EXPECT_EQ(one.fixture, 3u);
    EXPECT_EQ(one.params, param_bit(Param::Dimmer) | param_bit(Param::Cells));
    EXPECT_EQ(one.values.dimmer, 1.0f);
    EXPECT_EQ(one.values.cells, (std::vector<CellState>{{0, {1, 1, 1}}, {0.5f, {1, 0, 0}}, {0, {1, 1, 1}}}));
    EXPECT_EQ(list.cues[1].fixtures[0].params, param_bit(Param::Cells));
    EXPECT_EQ(list.cues[1].fixtures[0].values.cells,
              (std::vector<CellState>{{0, {1, 1, 1}}, {0.5f, {1, 0, 0}}, {0, {0, 0, 1}}}));

    const std::string text = io::cues_to_json(list, rig_);
    EXPECT_NE(text.find("\"301\": {\"Dimmer\": 1},\n       \"301.1\": {\"Dimmer\": 0, \"Color\": [1, 1, 1]},\n"
                        "       \"301.2\": {\"Dimmer\": 0.5, \"Color\": [1, 0, 0]},"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\"fixtures\": {\n       \"301.1\": {\"Dimmer\": 0"), std::string::npos) << text;
    ASSERT_TRUE(io::save_cues(file(), list, rig_));
    auto back = io::load_cues(file(), rig_);
    ASSERT_TRUE(back) << back.error().message;
    expect_same_list(list, *back);

    EXPECT_EQ(value_error("301.4", R"({"Dimmer": 1})"),
              name() + ": cues[0].fixtures.301.4: fixture 301 has no cell 4 (cells 1-3)");
    EXPECT_EQ(value_error("101.1", R"({"Dimmer": 1})"), name() + ": cues[0].fixtures.101.1: fixture 101 has no cells");
    EXPECT_EQ(value_error("301.1", R"({"Zoom": 10})"), name() + ": cues[0].fixtures.301.1: unknown field \"Zoom\"");
    EXPECT_EQ(value_error("301.1", R"({"Dimmer": 2})"),
              name() + ": cues[0].fixtures.301.1.Dimmer: 2 is out of range [0, 1]");
    EXPECT_EQ(value_error("301.x", R"({"Dimmer": 1})"),
              name() + ": cues[0].fixtures.301.x: \"301.x\" is not a fixture number");
    EXPECT_EQ(value_error("999.1", R"({"Dimmer": 1})"), name() + ": cues[0].fixtures.999.1: no fixture 999 in the rig");
}

TEST_F(CueFileTest, AnEmptyListSavesAndLoads) {
    CueList list;
    ASSERT_TRUE(io::save_cues(file(), list, rig_));
    EXPECT_EQ(read_text(file()),
              "{\n  \"version\": 1,\n  \"mode\": \"tracking\",\n  \"move_in_black\": false,\n  \"back_fade\": 1,\n"
              "  \"cues\": []\n}\n");
    auto back = io::load_cues(file(), rig_);
    ASSERT_TRUE(back) << back.error().message;
    expect_same_list(list, *back);
}

TEST_F(CueFileTest, DefaultsAndOtherForms) {
    // Numbers as JSON numbers, slots by name, group times that give only what differs.
    const CueList list = load_ok(R"({"version": 1, "cues": [
        {"number": 1},
        {"number": 2.25, "fade": 4, "delay": 1, "times": {"color": {"delay": 2}},
         "fixtures": {"201": {"Color": {"wheel": "Blue"}, "Gobo1": "Star", "Prism1": "8-facet circular"},
                      "101": {"Gobo2": {"slot": "Window"}, "Color": {"wheel": 0}}}},
        {"number": "10", "fixtures": {}}
    ]})");
    EXPECT_EQ(list.mode, CueMode::tracking);
    EXPECT_FALSE(list.move_in_black);
    EXPECT_EQ(list.back_fade_s, 1.0);
    ASSERT_EQ(list.cues.size(), 3u);
    const Cue& first = list.cues[0];
    EXPECT_EQ(first.number, CueNumber::whole(1));
    EXPECT_EQ(first.label, "");
    EXPECT_EQ(first.timing.fade_s, 3.0);
    EXPECT_EQ(first.timing.delay_s, 0.0);
    EXPECT_FALSE(first.follow_s);
    EXPECT_TRUE(first.fixtures.empty());

    const Cue& second = list.cues[1];
    EXPECT_EQ(second.number.thousandths, 2250);
    EXPECT_EQ(second.timing_of(ParamGroup::position).fade_s, 4.0);
    EXPECT_EQ(second.timing_of(ParamGroup::color).fade_s, 4.0);  // the cue's
    EXPECT_EQ(second.timing_of(ParamGroup::color).delay_s, 2.0);
    ASSERT_EQ(second.fixtures.size(), 2u);
    // In rig order, whatever the file's.
    EXPECT_EQ(second.fixtures[0].fixture, 0u);
    EXPECT_EQ(second.fixtures[1].fixture, 2u);
    const CueFixture& profile = second.fixtures[0];
    EXPECT_EQ(profile.values.color_slot, 0);
    EXPECT_EQ(profile.values.color, rig_.types[0].color_wheel->slots[0].color);
    EXPECT_EQ(profile.values.gobos[1].slot, 3);  // Window on the static wheel
    EXPECT_EQ(profile.values.gobos[1].shake_hz, 0.0f);
    const CueFixture& beam = second.fixtures[1];
    EXPECT_EQ(beam.params, param_bit(Param::Color) | param_bit(Param::Gobo1) | param_bit(Param::Prism1));
    const Wheel& colors = *rig_.types[2].color_wheel;
    ASSERT_EQ(colors.slots[14].name, "Blue");
    EXPECT_EQ(beam.values.color_slot, 14);
    EXPECT_EQ(beam.values.color, colors.slots[14].color);
    EXPECT_EQ(beam.values.gobos[0].slot, 2);  // Star is the beam's second gobo
    EXPECT_EQ(beam.values.prism_slot, 1);
    EXPECT_EQ(list.cues[2].number, CueNumber::whole(10));
}

TEST_F(CueFileTest, ShutterOpenOrClosedClearsTheStrobeRate) {
    const CueList list =
        load_ok(R"({"version": 1, "cues": [{"number": 1, "fixtures": {"102": {"Shutter1": "closed"}}}]})");
    ASSERT_EQ(list.cues.size(), 1u);
    ASSERT_EQ(list.cues[0].fixtures.size(), 1u);
    EXPECT_EQ(list.cues[0].fixtures[0].values.shutter, ShutterMode::closed);
    EXPECT_EQ(list.cues[0].fixtures[0].values.strobe_hz, 0.0f);
}

// ---------------------------------------------------------------------------------------------
// Validation errors

TEST_F(CueFileTest, MissingFile) {
    auto result = io::load_cues(dir() / "none.json", rig_);
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().message, (dir() / "none.json").string() + ": cannot open file");
}

TEST_F(CueFileTest, MalformedJson) {
    const std::string message = load_error("{\n  \"version\": 1\n  \"cues\": []\n}\n");
    const std::string prefix = name() + ":3:";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    EXPECT_NE(message.find(": malformed JSON: "), std::string::npos) << message;
}

TEST_F(CueFileTest, NotAnObject) { EXPECT_EQ(load_error("[1, 2]"), name() + ": expected an object, got [1,2]"); }

TEST_F(CueFileTest, MissingVersion) {
    EXPECT_EQ(load_error(R"({"cues": []})"), name() + ": missing field \"version\"");
}

TEST_F(CueFileTest, UnsupportedVersion) {
    EXPECT_EQ(load_error(R"({"version": 2, "cues": [], "newer": true})"),
              name() + ": version: 2 is not a supported version (this previs reads 1)");
}

TEST_F(CueFileTest, VersionNotAWholeNumber) {
    EXPECT_EQ(load_error(R"({"version": "1", "cues": []})"), name() + ": version: expected a whole number, got \"1\"");
}

TEST_F(CueFileTest, UnknownTopLevelField) {
    EXPECT_EQ(load_error(R"({"version": 1, "cues": [], "back_fade_time": 2})"),
              name() + ": unknown field \"back_fade_time\"");
}

TEST_F(CueFileTest, MissingCues) { EXPECT_EQ(load_error(R"({"version": 1})"), name() + ": missing field \"cues\""); }

TEST_F(CueFileTest, CuesNotAnArray) {
    EXPECT_EQ(load_error(R"({"version": 1, "cues": {}})"), name() + ": cues: expected an array, got {}");
}

TEST_F(CueFileTest, UnknownMode) {
    EXPECT_EQ(load_error(R"({"version": 1, "mode": "tracked", "cues": []})"),
              name() + ": mode: unknown mode \"tracked\" (tracking or cue_only)");
}

TEST_F(CueFileTest, ModeNotAString) {
    EXPECT_EQ(load_error(R"({"version": 1, "mode": 1, "cues": []})"), name() + ": mode: expected a string, got 1");
}

TEST_F(CueFileTest, MoveInBlackNotABoolean) {
    EXPECT_EQ(load_error(R"({"version": 1, "move_in_black": 1, "cues": []})"),
              name() + ": move_in_black: expected true or false, got 1");
}

TEST_F(CueFileTest, NegativeBackFade) {
    EXPECT_EQ(load_error(R"({"version": 1, "back_fade": -0.5, "cues": []})"),
              name() + ": back_fade: -0.5 is negative (times are seconds, >= 0)");
}

TEST_F(CueFileTest, UnknownCueField) {
    EXPECT_EQ(cues_error(R"({"number": 1, "time": 3})"), name() + ": cues[0]: unknown field \"time\"");
}

TEST_F(CueFileTest, CueNotAnObject) { EXPECT_EQ(cues_error("1"), name() + ": cues[0]: expected an object, got 1"); }

TEST_F(CueFileTest, MissingCueNumber) {
    EXPECT_EQ(cues_error(R"({"number": 1}, {"label": "x"})"), name() + ": cues[1]: missing field \"number\"");
}

TEST_F(CueFileTest, CueNumberWithFourDecimals) {
    EXPECT_EQ(cues_error(R"({"number": 1}, {"number": "1.2345"})"),
              name() +
                  ": cues[1].number: \"1.2345\" is not a cue number (such as 1, 1.5 or 12.125: at most three "
                  "decimals)");
}

TEST_F(CueFileTest, NegativeCueNumber) {
    EXPECT_EQ(cues_error(R"({"number": -1})"),
              name() + ": cues[0].number: -1 is not a cue number (such as 1, 1.5 or 12.125: at most three decimals)");
}

TEST_F(CueFileTest, CueNumberText) {
    EXPECT_EQ(cues_error(R"({"number": "one"})"),
              name() +
                  ": cues[0].number: \"one\" is not a cue number (such as 1, 1.5 or 12.125: at most three "
                  "decimals)");
}

TEST_F(CueFileTest, CueNumberOfTheWrongType) {
    EXPECT_EQ(cues_error(R"({"number": [1]})"),
              name() + ": cues[0].number: [1] is not a cue number (such as 1, 1.5 or 12.125: at most three decimals)");
}

TEST_F(CueFileTest, CueNumbersOutOfOrder) {
    EXPECT_EQ(cues_error(R"({"number": 1}, {"number": 2}, {"number": "1.5"})"),
              name() + ": cues[2].number: 1.5 is lower than cues[1]'s 2 (cue numbers must be strictly ascending)");
}

TEST_F(CueFileTest, DuplicateCueNumber) {
    // 2 and "2.0" are the same number.
    EXPECT_EQ(cues_error(R"({"number": 1}, {"number": 2}, {"number": "2.0"})"),
              name() + ": cues[2].number: duplicate cue number 2 (as cues[1])");
}

TEST_F(CueFileTest, NegativeFade) {
    EXPECT_EQ(cues_error(R"({"number": 1, "fade": -1})"),
              name() + ": cues[0].fade: -1 is negative (times are seconds, >= 0)");
}

TEST_F(CueFileTest, NegativeDelay) {
    EXPECT_EQ(cues_error(R"({"number": 1, "delay": -0.25})"),
              name() + ": cues[0].delay: -0.25 is negative (times are seconds, >= 0)");
}

TEST_F(CueFileTest, NegativeFollow) {
    EXPECT_EQ(cues_error(R"({"number": 1, "follow": -3})"),
              name() + ": cues[0].follow: -3 is negative (times are seconds, >= 0)");
}

TEST_F(CueFileTest, FadeNotANumber) {
    EXPECT_EQ(cues_error(R"({"number": 1, "fade": "3s"})"),
              name() + ": cues[0].fade: expected a number of seconds, got \"3s\"");
}

TEST_F(CueFileTest, LabelNotAString) {
    EXPECT_EQ(cues_error(R"({"number": 1, "label": 7})"), name() + ": cues[0].label: expected a string, got 7");
}

TEST_F(CueFileTest, UnknownGroupInTimes) {
    EXPECT_EQ(cues_error(R"({"number": 1, "times": {"colour": {"fade": 2}}})"),
              name() + ": cues[0].times.colour: unknown group; expected one of position, color, beam, intensity");
}

TEST_F(CueFileTest, UnknownFieldInAGroupTime) {
    EXPECT_EQ(cues_error(R"({"number": 1, "times": {"beam": {"fade": 2, "follow": 1}}})"),
              name() + ": cues[0].times.beam: unknown field \"follow\"");
}

TEST_F(CueFileTest, NegativeGroupFade) {
    EXPECT_EQ(cues_error(R"({"number": 1, "times": {"intensity": {"fade": -2}}})"),
              name() + ": cues[0].times.intensity.fade: -2 is negative (times are seconds, >= 0)");
}

TEST_F(CueFileTest, TimesNotAnObject) {
    EXPECT_EQ(cues_error(R"({"number": 1, "times": [2]})"), name() + ": cues[0].times: expected an object, got [2]");
}

TEST_F(CueFileTest, UnknownFixtureNumber) {
    EXPECT_EQ(cues_error(R"({"number": 1}, {"number": 2}, {"number": 3, "fixtures": {"101": {}, "999": {}}})"),
              name() + ": cues[2].fixtures.999: no fixture 999 in the rig");
}

TEST_F(CueFileTest, FixtureKeyNotANumber) {
    EXPECT_EQ(value_error("spot", "{}"), name() + ": cues[0].fixtures.spot: \"spot\" is not a fixture number");
}

TEST_F(CueFileTest, FixtureKeyWithALeadingZero) {
    EXPECT_EQ(value_error("0101", "{}"), name() + ": cues[0].fixtures.0101: \"0101\" is not a fixture number");
}

TEST_F(CueFileTest, FixturesNotAnObject) {
    EXPECT_EQ(cues_error(R"({"number": 1, "fixtures": [101]})"),
              name() + ": cues[0].fixtures: expected an object of fixture numbers, got [101]");
}

TEST_F(CueFileTest, FixtureValuesNotAnObject) {
    EXPECT_EQ(value_error("101", "0.5"), name() + ": cues[0].fixtures.101: expected an object, got 0.5");
}

TEST_F(CueFileTest, UnknownAttribute) {
    EXPECT_EQ(
        value_error("101", R"({"Dimmer": 1, "Gobo3": 2})"),
        name() +
            ": cues[0].fixtures.101.Gobo3: unknown attribute; expected one of Pan, Tilt, Zoom, Dimmer, "
            "Color, Gobo1, Gobo1Pos, Gobo2, Gobo2Pos, Prism1, Prism1Pos, Focus1, Iris, Frost1, Shutter1, Haze1, Fan1 "
            "or presets");
}

TEST_F(CueFileTest, AttributeNamesAreCaseSensitive) {
    const std::string message = value_error("101", R"({"dimmer": 1})");
    const std::string prefix = name() + ": cues[0].fixtures.101.dimmer: unknown attribute; expected one of Pan, ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
}

TEST_F(CueFileTest, DimmerAboveOne) {
    EXPECT_EQ(value_error("101", R"({"Dimmer": 1.5})"),
              name() + ": cues[0].fixtures.101.Dimmer: 1.5 is out of range [0, 1]");
}

TEST_F(CueFileTest, DimmerNotANumber) {
    EXPECT_EQ(value_error("101", R"({"Dimmer": "full"})"),
              name() + ": cues[0].fixtures.101.Dimmer: expected a number, got \"full\"");
}

TEST_F(CueFileTest, PanOutsideTheTypesRange) {
    EXPECT_EQ(value_error("101", R"({"Pan": 271})"),
              name() + ": cues[0].fixtures.101.Pan: 271 is out of range [-270, 270]");
}

TEST_F(CueFileTest, TiltOutsideTheBeamsRange) {
    EXPECT_EQ(value_error("201", R"({"Tilt": -130})"),
              name() + ": cues[0].fixtures.201.Tilt: -130 is out of range [-125, 125]");
}

TEST_F(CueFileTest, ZoomOutsideTheTypesRange) {
    EXPECT_EQ(value_error("101", R"({"Zoom": 60})"),
              name() + ": cues[0].fixtures.101.Zoom: 60 is out of range [5.5, 55]");
}

TEST_F(CueFileTest, IrisFocusFrostOutOfRange) {
    EXPECT_EQ(value_error("101", R"({"Iris": -0.1})"),
              name() + ": cues[0].fixtures.101.Iris: -0.1 is out of range [0, 1]");
    EXPECT_EQ(value_error("101", R"({"Focus1": 2})"),
              name() + ": cues[0].fixtures.101.Focus1: 2 is out of range [0, 1]");
    EXPECT_EQ(value_error("101", R"({"Frost1": 1.01})"),
              name() + ": cues[0].fixtures.101.Frost1: 1.01 is out of range [0, 1]");
}

TEST_F(CueFileTest, GoboSlotPastTheWheel) {
    EXPECT_EQ(value_error("102", R"({"Gobo1": 9})"),
              name() + ": cues[0].fixtures.102.Gobo1: 9 is out of range [0, 8] of the first gobo wheel");
}

TEST_F(CueFileTest, GoboSlotPastTheWheelInTheShakeForm) {
    EXPECT_EQ(value_error("102", R"({"Gobo1": {"slot": -1, "shake": 2}})"),
              name() + ": cues[0].fixtures.102.Gobo1.slot: -1 is out of range [0, 8] of the first gobo wheel");
}

TEST_F(CueFileTest, UnknownGoboName) {
    const std::string message = value_error("102", R"({"Gobo1": "Moon"})");
    const std::string prefix =
        name() + ": cues[0].fixtures.102.Gobo1: unknown slot \"Moon\" of the first gobo wheel (\"Open\", \"Star\", ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
}

TEST_F(CueFileTest, GoboSlotNotWhole) {
    EXPECT_EQ(value_error("102", R"({"Gobo1": 1.5})"),
              name() + ": cues[0].fixtures.102.Gobo1: expected a slot number or name, got 1.5");
}

TEST_F(CueFileTest, NegativeShake) {
    EXPECT_EQ(value_error("101", R"({"Gobo1": {"slot": 1, "shake": -2}})"),
              name() + ": cues[0].fixtures.101.Gobo1.shake: -2 is out of range [0, 100]");
}

TEST_F(CueFileTest, GoboWithoutSlot) {
    EXPECT_EQ(value_error("101", R"({"Gobo1": {"shake": 2}})"),
              name() + ": cues[0].fixtures.101.Gobo1: missing field \"slot\"");
}

TEST_F(CueFileTest, SecondGoboWheelTheTypeLacks) {
    EXPECT_EQ(value_error("102", R"({"Gobo2": 1})"),
              name() + ": cues[0].fixtures.102.Gobo2: fixture 102 has no second gobo wheel");
    EXPECT_EQ(value_error("102", R"({"Gobo2Pos": 10})"),
              name() + ": cues[0].fixtures.102.Gobo2Pos: fixture 102 has no second gobo wheel");
}

TEST_F(CueFileTest, PrismTheTypeLacks) {
    EXPECT_EQ(value_error("102", R"({"Prism1": 1})"),
              name() + ": cues[0].fixtures.102.Prism1: fixture 102 has no prism wheel");
    EXPECT_EQ(value_error("102", R"({"Prism1Pos": 1})"),
              name() + ": cues[0].fixtures.102.Prism1Pos: fixture 102 has no prism wheel");
}

TEST_F(CueFileTest, PrismSlotPastTheWheel) {
    EXPECT_EQ(value_error("101", R"({"Prism1": 3})"),
              name() + ": cues[0].fixtures.101.Prism1: 3 is out of range [0, 2] of the prism wheel");
}

TEST_F(CueFileTest, RotationOfTheWrongType) {
    EXPECT_EQ(value_error("101", R"({"Gobo1Pos": "fast"})"),
              name() +
                  ": cues[0].fixtures.101.Gobo1Pos: expected degrees or {\"rotation\": degrees, \"spin\": rpm}, "
                  "got \"fast\"");
}

TEST_F(CueFileTest, UnknownFieldInARotation) {
    EXPECT_EQ(value_error("101", R"({"Prism1Pos": {"rotation": 10, "speed": 3}})"),
              name() + ": cues[0].fixtures.101.Prism1Pos: unknown field \"speed\"");
}

TEST_F(CueFileTest, SpinNotANumber) {
    EXPECT_EQ(value_error("101", R"({"Gobo1Pos": {"spin": true}})"),
              name() + ": cues[0].fixtures.101.Gobo1Pos.spin: expected a number, got true");
}

TEST_F(CueFileTest, ColorComponentAboveOne) {
    EXPECT_EQ(value_error("101", R"({"Color": [1, 1.5, 0]})"),
              name() + ": cues[0].fixtures.101.Color: [1,1.5,0] has a component outside [0, 1]");
}

TEST_F(CueFileTest, ColorWithTwoComponents) {
    EXPECT_EQ(value_error("101", R"({"Color": [1, 0]})"),
              name() + ": cues[0].fixtures.101.Color: expected [x, y, z], got [1,0]");
}

TEST_F(CueFileTest, ColorOfTheWrongType) {
    EXPECT_EQ(value_error("101", R"({"Color": "red"})"),
              name() + ": cues[0].fixtures.101.Color: expected [r, g, b] or {\"wheel\": slot}, got \"red\"");
}

TEST_F(CueFileTest, ColorWheelSlotPastTheWheel) {
    EXPECT_EQ(value_error("102", R"({"Color": {"wheel": 9}})"),
              name() + ": cues[0].fixtures.102.Color.wheel: 9 is out of range [0, 8] of the colour wheel");
}

TEST_F(CueFileTest, ColorWithoutWheel) {
    EXPECT_EQ(value_error("102", R"({"Color": {"filter": [1, 1, 1]}})"),
              name() + ": cues[0].fixtures.102.Color: missing field \"wheel\"");
}

TEST_F(CueFileTest, ColorFilterOutOfRange) {
    EXPECT_EQ(value_error("101", R"({"Color": {"wheel": 1, "filter": [2, 0, 0]}})"),
              name() + ": cues[0].fixtures.101.Color.filter: [2,0,0] has a component outside [0, 1]");
}

TEST_F(CueFileTest, UnknownShutterState) {
    EXPECT_EQ(value_error("102", R"({"Shutter1": "half"})"),
              name() +
                  ": cues[0].fixtures.102.Shutter1: expected \"open\", \"closed\" or {\"strobe\": Hz}, "
                  "got \"half\"");
}

TEST_F(CueFileTest, StrobeRateOutOfRange) {
    EXPECT_EQ(value_error("102", R"({"Shutter1": {"strobe": 0}})"),
              name() + ": cues[0].fixtures.102.Shutter1.strobe: 0 is out of range (0, 100]");
    EXPECT_EQ(value_error("102", R"({"Shutter1": {"strobe": 150}})"),
              name() + ": cues[0].fixtures.102.Shutter1.strobe: 150 is out of range (0, 100]");
}

TEST_F(CueFileTest, StrobeWithoutRate) {
    EXPECT_EQ(value_error("102", R"({"Shutter1": {}})"),
              name() + ": cues[0].fixtures.102.Shutter1: missing field \"strobe\"");
}

// ---------------------------------------------------------------------------------------------
// Hardening: every number within its documented range, and files that are not cue files.

TEST_F(CueFileTest, ValuesOutsideTheirRanges) {
    const std::vector<std::pair<std::string, std::string>> table = {
        // 1e308 is finite as a double, infinite as the float a fixture state holds.
        {R"({"Pan": 1e308})", "Pan: 1e+308 is out of range [-270, 270]"},
        {R"({"Tilt": -1e308})", "Tilt: -1e+308 is out of range [-135, 135]"},
        {R"({"Zoom": 1e308})", "Zoom: 1e+308 is out of range [5.5, 55]"},
        {R"({"Dimmer": 1e308})", "Dimmer: 1e+308 is out of range [0, 1]"},
        {R"({"Color": [1e308, 0, 0]})", "Color: [1e+308,0,0] has a component outside [0, 1]"},
        {R"({"Gobo1Pos": 1e308})", "Gobo1Pos: 1e+308 is out of range [-720, 720]"},
        {R"({"Gobo1Pos": {"rotation": 0, "spin": 1e308}})", "Gobo1Pos.spin: 1e+308 is out of range [-1000, 1000]"},
        {R"({"Prism1Pos": {"rotation": -1e308}})", "Prism1Pos.rotation: -1e+308 is out of range [-720, 720]"},
        {R"({"Gobo2": {"slot": 1, "shake": 1e308}})", "Gobo2.shake: 1e+308 is out of range [0, 100]"},
        {R"({"Shutter1": {"strobe": 1e308}})", "Shutter1.strobe: 1e+308 is out of range (0, 100]"},
        {R"({"Shutter1": {"strobe": -1}})", "Shutter1.strobe: -1 is out of range (0, 100]"},
    };
    for (const auto& [values, expected] : table) {
        SCOPED_TRACE(values);
        EXPECT_EQ(value_error("101", values), name() + ": cues[0].fixtures.101." + expected);
    }
}

TEST_F(CueFileTest, TimesOfADayAtMost) {
    EXPECT_EQ(cues_error(R"({"number": 1, "fade": 1e308})"),
              name() + ": cues[0].fade: 1e+308 is longer than a day (times are seconds, at most 86400)");
    EXPECT_EQ(cues_error(R"({"number": 1, "follow": 86400.5})"),
              name() + ": cues[0].follow: 86400.5 is longer than a day (times are seconds, at most 86400)");
    EXPECT_EQ(load_error(R"({"version": 1, "back_fade": 1e308, "cues": []})"),
              name() + ": back_fade: 1e+308 is longer than a day (times are seconds, at most 86400)");
    EXPECT_EQ(load_ok(R"({"version": 1, "cues": [{"number": 1, "fade": 86400}]})").cues.at(0).timing.fade_s, 86400.0);
}

// A typo'd duplicate fails like an unknown field instead of keeping one of the two.
TEST_F(CueFileTest, DuplicateKeys) {
    EXPECT_EQ(value_error("101", R"({"Dimmer": 0.5, "Dimmer": 1})"),
              name() + ": cues[0].fixtures.101: duplicate field \"Dimmer\"");
    EXPECT_EQ(cues_error(R"({"number": 1, "fixtures": {"101": {}, "101": {"Dimmer": 1}}})"),
              name() + ": cues[0].fixtures: duplicate field \"101\"");
    EXPECT_EQ(cues_error(R"({"number": 1, "fade": 2, "fade": 3})"), name() + ": cues[0]: duplicate field \"fade\"");
}

TEST_F(CueFileTest, NumbersBeyondADoubleAndDeepNesting) {
    EXPECT_EQ(load_error(R"({"version": 1, "back_fade": 1e999, "cues": []})"),
              name() + ":1:33: number 1e999 is out of range");
    // "cues" opens level 2 at column 24; level 65 is 63 brackets on.
    EXPECT_EQ(load_error(R"({"version": 1, "cues": )" + test::nested_arrays(100000) + "}"),
              name() + ":1:87: nested deeper than 64 levels");
}

TEST_F(CueFileTest, FilesThatAreNotCueFiles) {
    const auto error = [&](const fs::path& file) {
        auto cues = io::load_cues(file, rig_);
        return cues ? std::string("loaded") : cues.error().message;
    };
    EXPECT_EQ(error("/dev/zero"), "/dev/zero: not a regular file (a character device)");
    test::make_fifo(dir() / "fifo.json");
    EXPECT_EQ(error(dir() / "fifo.json"), (dir() / "fifo.json").string() + ": not a regular file (a FIFO)");
    EXPECT_EQ(error(dir()), dir().string() + ": not a regular file (a directory)");
    test::make_sparse_file(file(), (std::uintmax_t(16) << 20) + 1);
    EXPECT_EQ(error(file()), name() + ": too large: 16777217 bytes, more than the 16 MiB a JSON file may have");
}

// ---------------------------------------------------------------------------------------------
// Atomic saves

TEST_F(CueFileTest, AtomicWriteCreatesAndReplaces) {
    const fs::path target = dir() / "notes.txt";
    ASSERT_TRUE(io::write_file_atomic(target, "first"));
    EXPECT_EQ(read_text(target), "first");
    ASSERT_TRUE(io::write_file_atomic(target, std::string(100000, 'x')));
    EXPECT_EQ(read_text(target), std::string(100000, 'x'));
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"notes.txt"});  // no temporary left
}

TEST_F(CueFileTest, AtomicWriteKeepsTheReplacedFilesPermissions) {
    const fs::path target = dir() / "notes.txt";
    write_text(target, "old");
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(io::write_file_atomic(target, "new"));
    EXPECT_EQ(fs::status(target).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(CueFileTest, AtomicWriteIntoAMissingDirectory) {
    const fs::path target = dir() / "missing" / "cues.json";
    auto saved = io::write_file_atomic(target, "x");
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message, target.string() + ": cannot save: create temporary: " + std::strerror(ENOENT));
    EXPECT_TRUE(list_dir(dir()).empty());
}

TEST_F(CueFileTest, FailedRenameLeavesTheTargetAndNoTemporary) {
    // The target is a non-empty directory: the temporary is written, the rename fails.
    const fs::path target = dir() / "cues.json";
    write_text(target / "keep.txt", "precious");
    auto saved = io::write_file_atomic(target, "new");
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message, target.string() + ": cannot save: rename: " + std::strerror(EISDIR));
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
    EXPECT_EQ(read_text(target / "keep.txt"), "precious");
}

TEST_F(CueFileTest, InterruptedSaveLeavesTheOldFileAndNoTemporary) {
    ASSERT_TRUE(io::save_cues(file(), every_kind(rig_), rig_));
    const std::string old = read_text(file());
    fs::path seen;
    // What save_cues does, interrupted after the temporary is complete and before the rename.
    auto saved = io::write_file_atomic(file(), io::cues_to_json(CueList{}, rig_), [&](const fs::path& temporary) {
        seen = temporary;
        EXPECT_EQ(temporary.parent_path(), dir());
        EXPECT_EQ(read_text(temporary), io::cues_to_json(CueList{}, rig_));
        return Result<void>(fail("interrupted"));
    });
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message, "interrupted");
    EXPECT_FALSE(seen.empty());
    EXPECT_FALSE(fs::exists(seen));
    EXPECT_EQ(read_text(file()), old);
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
    auto back = io::load_cues(file(), rig_);
    ASSERT_TRUE(back) << back.error().message;
    expect_same_list(every_kind(rig_), *back);
}

TEST_F(CueFileTest, SaveKilledBeforeTheRenameLeavesTheOldFile) {
    // A real crash: a child process dies in the middle of the save. It cannot clean up, so its
    // temporary stays, but the file is the old one, whole.
    ASSERT_TRUE(io::save_cues(file(), every_kind(rig_), rig_));
    const std::string old = read_text(file());
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        (void)io::write_file_atomic(file(), "{}", [](const fs::path&) -> Result<void> {
            ::raise(SIGKILL);
            return {};
        });
        ::_exit(1);  // not reached unless the hook was skipped
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child exited with " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), SIGKILL);
    EXPECT_EQ(read_text(file()), old);
    const std::vector<std::string> names = list_dir(dir());
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names[1], "cues.json");
    EXPECT_EQ(names[0].substr(0, 9), ".cues.tmp") << names[0];  // hidden, beside the file
    EXPECT_EQ(read_text(dir() / names[0]), "{}");               // complete on disk before the rename
    ASSERT_TRUE(io::load_cues(file(), rig_));
}

TEST_F(CueFileTest, SaveOverADirectoryFailsAndLeavesIt) {
    write_text(file() / "keep.txt", "precious");
    auto saved = io::save_cues(file(), every_kind(rig_), rig_);
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message, name() + ": cannot save: rename: " + std::strerror(EISDIR));
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
}

// ---------------------------------------------------------------------------------------------
// Autosave and recovery

TEST_F(CueFileTest, AutosaveIsBesideTheFile) {
    EXPECT_EQ(io::autosave_path("/shows/demo/cues.json"), fs::path("/shows/demo/cues.json.autosave"));
    EXPECT_EQ(io::autosave_path("cues.json"), fs::path("cues.json.autosave"));
}

TEST_F(CueFileTest, NoAutosaveNothingToRecover) {
    ASSERT_TRUE(io::save_cues(file(), every_kind(rig_), rig_));
    EXPECT_EQ(io::newer_autosave(file()), std::nullopt);
    EXPECT_EQ(io::newer_autosave(dir() / "never.json"), std::nullopt);
}

TEST_F(CueFileTest, NewerAutosaveIsOfferedAndRecovers) {
    const CueList saved = load_ok(R"({"version": 1, "cues": [{"number": 1, "label": "saved"}]})");
    CueList edited = every_kind(rig_);
    ASSERT_TRUE(io::autosave_cues(file(), edited, rig_));
    const fs::path autosave = dir() / "cues.json.autosave";
    ASSERT_TRUE(fs::exists(autosave));
    // Timestamps set outright: file systems with coarse clocks could make them equal.
    fs::last_write_time(file(), fs::last_write_time(autosave) - std::chrono::seconds(10));
    ASSERT_EQ(io::newer_autosave(file()), autosave);

    auto recovered = io::load_cues(*io::newer_autosave(file()), rig_);
    ASSERT_TRUE(recovered) << recovered.error().message;
    expect_same_list(edited, *recovered);
    auto still = io::load_cues(file(), rig_);
    ASSERT_TRUE(still);
    expect_same_list(saved, *still);  // the file itself is untouched

    // Saving the recovered list for real, then discarding the autosave: nothing left to offer.
    ASSERT_TRUE(io::save_cues(file(), *recovered, rig_));
    ASSERT_TRUE(io::discard_autosave(file()));
    EXPECT_FALSE(fs::exists(autosave));
    EXPECT_EQ(io::newer_autosave(file()), std::nullopt);
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
    ASSERT_TRUE(io::discard_autosave(file()));  // none is fine
}

TEST_F(CueFileTest, OlderAutosaveIsNotOffered) {
    ASSERT_TRUE(io::autosave_cues(file(), every_kind(rig_), rig_));
    ASSERT_TRUE(io::save_cues(file(), CueList{}, rig_));
    fs::last_write_time(io::autosave_path(file()), fs::last_write_time(file()) - std::chrono::seconds(10));
    EXPECT_EQ(io::newer_autosave(file()), std::nullopt);
}

TEST_F(CueFileTest, AutosaveOfANeverSavedFileIsOffered) {
    ASSERT_TRUE(io::autosave_cues(file(), every_kind(rig_), rig_));
    EXPECT_FALSE(fs::exists(file()));
    EXPECT_EQ(io::newer_autosave(file()), io::autosave_path(file()));
}

// A show session on rig_ whose cue list is kept in file() (its show file beside it).
ShowSession session_on(const Rig& rig, CueList list, ShowSession::Time now) {
    Show show;
    show.rig = rig;
    show.fixture_states.resize(rig.fixtures.size());
    return ShowSession(std::move(show), std::move(list), {}, now);
}

// The window's cue list kept in its file: a label edit autosaved once the clock has it due, the
// next start recovering it as unsaved changes, a save making all clean again.
TEST_F(CueFileTest, SessionAutosavedWhenDueRecoveredAndSaved) {
    using namespace std::chrono_literals;
    const CueSession::Time t0 = CueSession::Time{} + 1000s;
    ASSERT_TRUE(io::save_cues(file(), every_kind(rig_), rig_));
    io::SessionFiles files(dir() / "show.json", file());
    ShowSession session = session_on(rig_, every_kind(rig_), t0);
    CueDetails details = details_of(session.cues().list().cues[0]);
    details.label = "edited";
    session.cues().set_details(0, details, t0);
    ASSERT_TRUE(session.autosave(files, t0 + 4s));
    EXPECT_FALSE(fs::exists(io::autosave_path(file())));
    ASSERT_TRUE(session.autosave(files, t0 + 5s));
    const auto written = fs::last_write_time(io::autosave_path(file()));
    fs::last_write_time(io::autosave_path(file()), written - 1s);
    ASSERT_TRUE(session.autosave(files, t0 + 60s));  // written once
    ASSERT_TRUE(session.autosave(files, t0 + 60s, true));
    EXPECT_EQ(fs::last_write_time(io::autosave_path(file())), written - 1s);
    fs::last_write_time(file(), written - 10s);

    // The next start: the file still has the old label, the autosave is offered.
    const auto recovery = io::newer_autosave(file());
    ASSERT_EQ(recovery, io::autosave_path(file()));
    CueSession next(*io::load_cues(file(), rig_));
    EXPECT_EQ(next.list().cues[0].label, every_kind(rig_).cues[0].label);
    ASSERT_TRUE(io::recover_session(next, *recovery, rig_, t0 + 100s));
    expect_same_list(session.cues().list(), next.list());
    EXPECT_TRUE(next.autosave().dirty());
    const auto missing = io::recover_session(next, dir() / "gone.json", rig_, t0 + 100s);
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().message, (dir() / "gone.json").string() + ": cannot open file");
    expect_same_list(session.cues().list(), next.list());  // nothing half-applied

    ShowSession reopened = session_on(rig_, next.list(), t0 + 100s);
    ASSERT_TRUE(reopened.save_cues(files));
    EXPECT_FALSE(reopened.cues().autosave().dirty());
    EXPECT_EQ(list_dir(dir()), std::vector<std::string>{"cues.json"});
    expect_same_list(next.list(), *io::load_cues(file(), rig_));
}

// A change is written at once when the window closes; a failed autosave is tried again after the
// delay, not every frame.
TEST_F(CueFileTest, SessionAutosaveWhenClosingAndAfterAFailure) {
    using namespace std::chrono_literals;
    const CueSession::Time t0 = CueSession::Time{} + 1000s;
    io::SessionFiles files(dir() / "show.json", file());
    ShowSession session = session_on(rig_, every_kind(rig_), t0);
    session.cues().set_move_in_black(false, t0);
    ASSERT_TRUE(session.autosave(files, t0, true));
    EXPECT_TRUE(fs::exists(io::autosave_path(file())));
    EXPECT_FALSE(session.cues().autosave().pending());

    const fs::path missing = dir() / "missing" / "cues.json";
    io::SessionFiles nowhere(dir() / "missing" / "show.json", missing);
    session.cues().set_move_in_black(true, t0 + 1s);
    const auto failed = session.autosave(nowhere, t0 + 6s);
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error().message,
              io::autosave_path(missing).string() + ": cannot save: create temporary: " + std::strerror(ENOENT));
    EXPECT_TRUE(session.autosave(nowhere, t0 + 10900ms));  // not due yet: nothing tried
    EXPECT_FALSE(session.autosave(nowhere, t0 + 11s));     // due again, fails again
}

// Every light of the demo is a fixture its cues reach: the preset lights every one of them, the
// blackout leaves none on (each spot the renderer gets is dark, whatever it points at). The
// hazer's spot is dark throughout.
TEST(DemoCues, TheBlackoutLeavesNoLightOn) {
    auto show = io::load_show(source_dir / "venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    auto cues = io::load_cues(show->cues, show->rig);
    ASSERT_TRUE(cues) << cues.error().message;
    const auto spots_at_end_of = [&](std::size_t cue) {
        const StillMoment moment = still_moment(*cues, cue);
        const PlaybackState state = evaluate_playback(moment.list, moment.events, show->fixture_states, moment.time_s);
        return frame_spots(*show, apply_playback(state, show->fixture_states), moment.time_s, 1.0 / 30.0);
    };
    const std::vector<Spot> preset = spots_at_end_of(0);
    ASSERT_EQ(preset.size(), 27u);
    for (const Spot& s : preset)
        if (s.name == "Hazer") {
            EXPECT_EQ(s.intensity * s.candela, 0.0f);
        } else {
            EXPECT_GT(s.intensity * s.candela, 0.0f) << s.name;
        }
    ASSERT_EQ(cues->cues.back().label, "blackout");
    const std::vector<Spot> blackout = spots_at_end_of(cues->cues.size() - 1);
    ASSERT_EQ(blackout.size(), 27u);
    for (const Spot& s : blackout) EXPECT_EQ(s.intensity, 0.0f) << s.name;
}

// ---------------------------------------------------------------------------------------------
// The show file's "cues"

class ShowCuesTest : public test::TempDirTest {
protected:
    ShowCuesTest() : TempDirTest("previs-show-cues-") {}

    fs::path write_show(const std::string& extra) {
        write_text(dir() / "venue.json", R"({
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1] } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})");
        write_text(dir() / "show.json", R"({"venue": "venue.json")" + extra + "}");
        return dir() / "show.json";
    }
};

TEST_F(ShowCuesTest, RelativeToTheShowFile) {
    auto show = io::load_show(write_show(R"(, "cues": "lists/cues.json")"), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_EQ(show->cues, dir() / "lists/cues.json");  // named only: it need not exist yet
}

TEST_F(ShowCuesTest, NoneWhenAbsent) {
    auto show = io::load_show(write_show(""), gobo_dir);
    ASSERT_TRUE(show) << show.error().message;
    EXPECT_TRUE(show->cues.empty());
}

TEST_F(ShowCuesTest, NotAString) {
    auto show = io::load_show(write_show(R"(, "cues": 3)"), gobo_dir);
    ASSERT_FALSE(show);
    EXPECT_EQ(show.error().message, (dir() / "show.json").string() + ": cues: expected a string, got 3");
}

TEST_F(ShowCuesTest, Empty) {
    auto show = io::load_show(write_show(R"(, "cues": "")"), gobo_dir);
    ASSERT_FALSE(show);
    EXPECT_EQ(show.error().message, (dir() / "show.json").string() + ": cues: expected a non-empty string, got \"\"");
}

}  // namespace
