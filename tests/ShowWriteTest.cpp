// previs::io: writing show files. A saved show reloads to the same show (the demo's rig, and every
// field of a look with literal values), saving that gives the same bytes, the format is exact,
// a failed save leaves the old file, and the autosave sits beside the file for recovery.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/history.hpp"
#include "previs/core/cue_edit.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/show_document.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/show_file.hpp"
#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path gobo_dir = source_dir / "gobos";

using test::list_dir;
using test::read_text;
using test::write_text;

const char* minimal_venue = R"({
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1] } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})";

// Two fixtures of types with different wheels: the profile has a colour wheel with CMY, two gobo
// wheels and a prism; the spot a colour wheel and one gobo wheel. No looks: both at home.
const char* two_fixtures =
    R"({"venue": "venue.json", "exposure_ev100": 7.5, "house_lux": 0.24, "cues": "cues/main.json",
  "rig": {"fixture_types": {"spot": "spot_60", "profile": "profile_1200"},
          "fixtures": [
            {"number": 101, "name": "Profile 1", "type": "profile", "mode": "Basic", "universe": 2, "address": 11,
             "position": [-1.5, 0.25, 6.2], "mounting": [0, 0, 90]},
            {"number": 7, "name": "Spot 1", "type": "spot", "address": 1, "position": [2, -3.75, 0.5],
             "mounting": [180, 0, 0]}]}})";

void expect_same_state(const FixtureState& a, const FixtureState& b, const std::string& who) {
    SCOPED_TRACE(who);
    EXPECT_EQ(a.pan_deg, b.pan_deg);
    EXPECT_EQ(a.tilt_deg, b.tilt_deg);
    EXPECT_EQ(a.zoom_deg, b.zoom_deg);
    EXPECT_EQ(a.dimmer, b.dimmer);
    EXPECT_EQ(a.color, b.color);
    EXPECT_EQ(a.color_slot, b.color_slot);
    for (std::size_t w = 0; w < 2; ++w) {
        EXPECT_EQ(a.gobos[w].slot, b.gobos[w].slot) << "wheel " << w;
        EXPECT_EQ(a.gobos[w].rotation_deg, b.gobos[w].rotation_deg) << "wheel " << w;
        EXPECT_EQ(a.gobos[w].spin_rpm, b.gobos[w].spin_rpm) << "wheel " << w;
        EXPECT_EQ(a.gobos[w].shake_hz, b.gobos[w].shake_hz) << "wheel " << w;
    }
    EXPECT_EQ(a.prism_slot, b.prism_slot);
    EXPECT_EQ(a.prism_rotation_deg, b.prism_rotation_deg);
    EXPECT_EQ(a.prism_spin_rpm, b.prism_spin_rpm);
    EXPECT_EQ(a.focus, b.focus);
    EXPECT_EQ(a.iris, b.iris);
    EXPECT_EQ(a.frost, b.frost);
    EXPECT_EQ(a.shutter, b.shutter);
    EXPECT_EQ(a.strobe_hz, b.strobe_hz);
    EXPECT_EQ(a.haze_output, b.haze_output);
    EXPECT_EQ(a.fan, b.fan);
}

// Everything a show file holds: the names it gives, the exposure, the rig and its looks.
void expect_same_show(const Show& a, const Show& b) {
    EXPECT_EQ(a.venue_file, b.venue_file);
    EXPECT_EQ(a.venue.objects.size(), b.venue.objects.size());
    EXPECT_EQ(a.exposure_ev100, b.exposure_ev100);
    EXPECT_EQ(a.house_lux, b.house_lux);
    EXPECT_EQ(a.atmosphere, b.atmosphere);
    EXPECT_EQ(a.cues, b.cues);
    EXPECT_EQ(a.dmx_input, b.dmx_input);
    ASSERT_EQ(a.type_refs.size(), b.type_refs.size());
    for (std::size_t t = 0; t < a.type_refs.size(); ++t) {
        EXPECT_EQ(a.type_refs[t].name, b.type_refs[t].name);
        EXPECT_EQ(a.type_refs[t].file, b.type_refs[t].file);
        EXPECT_EQ(a.rig.types[t].name, b.rig.types[t].name);
    }
    ASSERT_EQ(a.rig.fixtures.size(), b.rig.fixtures.size());
    ASSERT_EQ(a.fixture_states.size(), b.fixture_states.size());
    for (std::size_t i = 0; i < a.rig.fixtures.size(); ++i) {
        const Fixture &f = a.rig.fixtures[i], &g = b.rig.fixtures[i];
        EXPECT_EQ(f.number, g.number);
        EXPECT_EQ(f.name, g.name);
        EXPECT_EQ(f.type, g.type);
        EXPECT_EQ(f.mode, g.mode);
        EXPECT_EQ(f.universe, g.universe);
        EXPECT_EQ(f.address, g.address);
        EXPECT_EQ(f.position, g.position);
        EXPECT_EQ(f.mounting_deg, g.mounting_deg);
        expect_same_state(a.fixture_states[i], b.fixture_states[i], f.name);
    }
    ASSERT_EQ(a.gobos.size(), b.gobos.size());
    for (std::size_t i = 0; i < a.gobos.size(); ++i) EXPECT_EQ(a.gobos[i].name, b.gobos[i].name);
    EXPECT_EQ(a.saved_cameras, b.saved_cameras);
}

class ShowWriteTest : public test::TempDirTest {
protected:
    ShowWriteTest() : TempDirTest("previs-show-write-") {}

    fs::path write_show(const std::string& text) {
        write_text(dir() / "venue.json", minimal_venue);
        write_text(dir() / "show.json", text);
        return dir() / "show.json";
    }

    Show load(const fs::path& file) {
        auto show = io::load_show(file, gobo_dir);
        EXPECT_TRUE(show) << show.error().message;
        return show ? std::move(*show) : Show{};
    }

    std::string load_error(const std::string& text) {
        auto show = io::load_show(write_show(text), gobo_dir);
        if (show) {
            ADD_FAILURE() << "loaded, expected an error";
            return {};
        }
        return show.error().message;
    }

    // The two fixtures with the profile's look `look` (a JSON object).
    std::string with_profile_look(const std::string& look) {
        std::string text = two_fixtures;
        const std::string at = "\"mounting\": [0, 0, 90]";
        return text.replace(text.find(at), at.size(), at + ", \"look\": " + look);
    }

    std::string show_path() const { return (dir() / "show.json").string(); }
};

// Every field of a look, with values a float prints badly (0.1, 0.24, -123.456), a colour wheel
// slot under a CMY filter and one on its own, a shaking gobo, a closed shutter and a strobe.
void set_every_field(Show& show) {
    FixtureState& p = show.fixture_states[0];
    p.pan_deg = -123.456f;
    p.tilt_deg = 0.1f;
    p.zoom_deg = 12.3f;
    p.dimmer = 0.24f;
    p.color_slot = 2;  // "Deep Blue"
    p.color = {0.3f, 0.6f, 0.9f};
    p.gobos[0] = {.slot = 3, .rotation_deg = -45.5f, .spin_rpm = 12.5f, .shake_hz = 2.5f};  // "Breakup"
    p.gobos[1] = {.slot = 1, .rotation_deg = 0.0f, .spin_rpm = -3.0f, .shake_hz = 0.0f};    // "Dots"
    p.prism_slot = 2;                                                                       // "4-facet linear"
    p.prism_rotation_deg = 30.0f;
    p.prism_spin_rpm = 1.5f;
    p.focus = 0.7f;
    p.iris = 0.45f;
    p.frost = 0.05f;
    p.shutter = ShutterMode::closed;
    p.strobe_hz = 0.0f;

    FixtureState& s = show.fixture_states[1];
    s.pan_deg = 10.0f;
    s.tilt_deg = -20.0f;
    s.dimmer = 1.0f;
    s.color_slot = 6;  // "Blue", its own colour
    s.color = show.rig.types[show.rig.fixtures[1].type].color_wheel->slots[6].color;
    s.gobos[0] = {};
    s.shutter = ShutterMode::strobe;
    s.strobe_hz = 12.5f;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Round trips

TEST_F(ShowWriteTest, EveryLookFieldRoundTripsExactly) {
    Show show = load(write_show(two_fixtures));
    ASSERT_EQ(show.fixture_states.size(), 2u);
    set_every_field(show);
    ASSERT_TRUE(io::save_show(dir() / "saved.json", show));
    const Show back = load(dir() / "saved.json");
    expect_same_show(show, back);
    ASSERT_TRUE(io::save_show(dir() / "again.json", back));
    EXPECT_EQ(read_text(dir() / "again.json"), read_text(dir() / "saved.json"));
}

TEST_F(ShowWriteTest, SavedFormat) {
    Show show = load(write_show(two_fixtures));
    set_every_field(show);
    EXPECT_EQ(io::show_to_json(show, dir() / "show.json"), R"({
  "venue": "venue.json",
  "exposure_ev100": 7.5,
  "house_lux": 0.24,
  "atmosphere": {"haze": 0, "anisotropy": 0.7, "scattering_albedo": 0.95},
  "cues": "cues/main.json",
  "rig": {
    "fixture_types": {"profile": "profile_1200", "spot": "spot_60"},
    "fixtures": [
      {"number": 101, "name": "Profile 1", "type": "profile", "mode": "Basic", "universe": 2, "address": 11, "position": [-1.5, 0.25, 6.2], "mounting": [0, 0, 90],
       "look": {"pan": -123.456, "tilt": 0.1, "zoom": 12.3, "dimmer": 0.24, "color": {"wheel": "Deep Blue", "filter": [0.3, 0.6, 0.9]}, "gobo1": "Breakup", "gobo1_rotation": -45.5, "gobo1_spin_rpm": 12.5, "gobo1_shake_hz": 2.5, "gobo2": "Dots", "gobo2_rotation": 0, "gobo2_spin_rpm": -3, "prism": "4-facet linear", "prism_rotation": 30, "prism_spin_rpm": 1.5, "iris": 0.45, "focus": 0.7, "frost": 0.05, "shutter": "closed", "strobe_hz": 0}},
      {"number": 7, "name": "Spot 1", "type": "spot", "mode": "8-channel", "universe": 1, "address": 1, "position": [2, -3.75, 0.5], "mounting": [180, 0, 0],
       "look": {"pan": 10, "tilt": -20, "zoom": 16, "dimmer": 1, "color": "Blue", "gobo1": "Open", "gobo1_rotation": 0, "gobo1_spin_rpm": 0, "iris": 1, "focus": 0.5, "frost": 0, "strobe_hz": 12.5}}
    ]
  }
}
)");
}

// The atmosphere, with values a float prints badly, and a hazer's output and fan: written as the
// reader takes them (the hazer's fields only for the hazer), read back the same, saved again the
// same bytes.
TEST_F(ShowWriteTest, AtmosphereAndAHazerRoundTripExactly) {
    Show show = load(write_show(R"({"venue": "venue.json", "atmosphere": {"haze": 12.3},
      "rig": {"fixture_types": {"hazer": "hazer", "spot": "spot_60"},
              "fixtures": [{"number": 301, "name": "Hazer", "type": "hazer", "universe": 2, "address": 301, "position": [-4.5, 3.5, 0.15]},
                           {"number": 7, "name": "Spot 1", "type": "spot", "address": 1}]}})"));
    ASSERT_EQ(show.fixture_states.size(), 2u);
    EXPECT_EQ(show.atmosphere.haze_percent, 12.3f);
    show.atmosphere.anisotropy = -0.1f;
    show.atmosphere.scattering_albedo = 0.33f;
    show.fixture_states[0].haze_output = 0.6f;
    show.fixture_states[0].fan = 0.1f;
    const std::string text = io::show_to_json(show, dir() / "show.json");
    EXPECT_NE(text.find("\n  \"atmosphere\": {\"haze\": 12.3, \"anisotropy\": -0.1, \"scattering_albedo\": 0.33},\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(R"("strobe_hz": 0, "haze_output": 0.6, "fan": 0.1}})"), std::string::npos) << text;
    EXPECT_EQ(text.find("haze_output"), text.rfind("haze_output")) << "the spot's look has no hazer fields";

    ASSERT_TRUE(io::save_show(dir() / "saved.json", show));
    const Show back = load(dir() / "saved.json");
    expect_same_show(show, back);
    ASSERT_TRUE(io::save_show(dir() / "again.json", back));
    EXPECT_EQ(read_text(dir() / "again.json"), read_text(dir() / "saved.json"));

    // The autosave keeps them too.
    ASSERT_TRUE(io::autosave_show(dir() / "show.json", show));
    expect_same_show(show, load(io::autosave_path(dir() / "show.json")));
}

TEST_F(ShowWriteTest, DmxInputRoundTripsExactly) {
    Show show =
        load(write_show(R"({"venue": "venue.json", "dmx_input": {"artnet": [{"universe": 0, "previs_universe": 1},
      {"net": 1, "sub_net": 2, "universe": 3, "previs_universe": 4}], "sacn": [2, 3]}})"));
    EXPECT_EQ(show.dmx_input, (DmxInput{{{0, 0, 0, 1}, {1, 2, 3, 4}}, {2, 3}}));
    const std::string text = io::show_to_json(show, dir() / "show.json");
    EXPECT_NE(
        text.find(
            "\n  \"dmx_input\": {\"artnet\": [{\"net\": 0, \"sub_net\": 0, \"universe\": 0, \"previs_universe\": 1}, "
            "{\"net\": 1, \"sub_net\": 2, \"universe\": 3, \"previs_universe\": 4}], \"sacn\": [2, 3]},\n"),
        std::string::npos)
        << text;
    ASSERT_TRUE(io::save_show(dir() / "saved.json", show));
    expect_same_show(show, load(dir() / "saved.json"));
    show.dmx_input.artnet.clear();
    EXPECT_NE(io::show_to_json(show, dir() / "show.json").find("\n  \"dmx_input\": {\"sacn\": [2, 3]},\n"),
              std::string::npos);
}

TEST_F(ShowWriteTest, AnEmptyRigAndNoCueFile) {
    Show show = load(write_show(R"({"venue": "venue.json"})"));
    const std::string text = io::show_to_json(show, dir() / "show.json");
    EXPECT_EQ(text, R"({
  "venue": "venue.json",
  "exposure_ev100": 6,
  "house_lux": 8,
  "atmosphere": {"haze": 0, "anisotropy": 0.7, "scattering_albedo": 0.95},
  "rig": {
    "fixture_types": {},
    "fixtures": []
  }
}
)");
    ASSERT_TRUE(io::save_show(dir() / "show.json", show));
    expect_same_show(show, load(dir() / "show.json"));
}

// Cameras saved with the show: read after the venue's, written one a line as a venue file lists
// them (the fov always, defaults too), read back the same, saved again the same bytes.
TEST_F(ShowWriteTest, SavedCamerasRoundTripExactly) {
    Show show = load(write_show(R"({"venue": "venue.json", "cameras": [
      {"name": "balcony", "position": [1.5, -12.25, 6], "target": [0, 0.5, 1], "fov": 35.5},
      {"name": "wings", "position": [9, 0, 3]}]})"));
    ASSERT_EQ(show.saved_cameras.size(), 2u);
    EXPECT_EQ(show.saved_cameras[0],
              (Camera{.name = "balcony", .position = {1.5f, -12.25f, 6}, .target = {0, 0.5f, 1}, .fov_deg = 35.5f}));
    EXPECT_EQ(show.saved_cameras[1],
              (Camera{.name = "wings", .position = {9, 0, 3}, .target = {0, 0, 1}, .fov_deg = 45}));
    EXPECT_EQ(show.find_camera("wings"), std::optional<std::size_t>(2));  // after the venue's foh
    show.saved_cameras[1].fov_deg = 0.1f;
    EXPECT_EQ(io::show_to_json(show, dir() / "show.json"), R"({
  "venue": "venue.json",
  "exposure_ev100": 6,
  "house_lux": 8,
  "atmosphere": {"haze": 0, "anisotropy": 0.7, "scattering_albedo": 0.95},
  "rig": {
    "fixture_types": {},
    "fixtures": []
  },
  "cameras": [
    {"name": "balcony", "position": [1.5, -12.25, 6], "target": [0, 0.5, 1], "fov": 35.5},
    {"name": "wings", "position": [9, 0, 3], "target": [0, 0, 1], "fov": 0.1}
  ]
}
)");
    ASSERT_TRUE(io::save_show(dir() / "saved.json", show));
    const Show back = load(dir() / "saved.json");
    expect_same_show(show, back);
    ASSERT_TRUE(io::save_show(dir() / "again.json", back));
    EXPECT_EQ(read_text(dir() / "again.json"), read_text(dir() / "saved.json"));
}

// The demo's rig, looks given by aim points and wheel slot names, saved beside it: the same
// show, and then the same bytes.
TEST_F(ShowWriteTest, DemoRigSavesLoadsAndSavesTheSameBytes) {
    const fs::path demo = dir() / "demo";
    fs::copy(source_dir / "venues/demo", demo, fs::copy_options::recursive);
    const Show original = load(demo / "show.json");
    ASSERT_GE(original.rig.fixtures.size(), 16u);
    ASSERT_TRUE(io::save_show(demo / "saved.json", original));
    const Show back = load(demo / "saved.json");
    expect_same_show(original, back);
    EXPECT_EQ(back.cues, demo / "cues.json");
    ASSERT_TRUE(io::save_show(demo / "again.json", back));
    EXPECT_EQ(read_text(demo / "again.json"), read_text(demo / "saved.json"));
}

// Undo and redo as the window does them: the demo edited through the rig API (a type and three
// fixtures added, hung, given a look, one repatched, two deleted), each state committed to a
// History<ShowDocument> and saved. Every undo saves the show and cue files saved before that edit,
// byte for byte, down to those saved before the first; every redo those saved after it.
TEST_F(ShowWriteTest, UndoAndRedoOfRigEditsSaveTheSameBytesAgain) {
    const fs::path demo = dir() / "demo";
    fs::copy(source_dir / "venues/demo", demo, fs::copy_options::recursive);
    Show show = load(demo / "show.json");
    auto loaded_cues = io::load_cues(demo / "cues.json", show.rig);
    ASSERT_TRUE(loaded_cues) << loaded_cues.error().message;
    CueList cues = std::move(*loaded_cues);
    // The programmer holds nothing: the document is the show's and the cue list's.
    const auto document = [&] { return capture(show, cues, Stage(show.fixture_states), Stage::Time{}); };
    const auto saved = [&] {
        EXPECT_TRUE(io::save_show(demo / "saved.json", show));
        EXPECT_TRUE(io::save_cues(demo / "saved-cues.json", cues, show.rig));
        return read_text(demo / "saved.json") + read_text(demo / "saved-cues.json");
    };
    History<ShowDocument> history(document());
    std::vector<std::string> saves{saved()};
    const auto commit = [&] {
        EXPECT_TRUE(history.commit(document()));
        saves.push_back(saved());
        EXPECT_NE(saves.back(), saves[saves.size() - 2]) << "edit " << saves.size() - 1 << " changed nothing";
    };
    const auto edit = [&](const Result<RigEdit>& planned) {
        ASSERT_TRUE(planned) << planned.error().message;
        remap_cue_fixtures(cues, apply_rig_edit(show, *planned));
    };

    const std::size_t demo_fixtures = show.rig.fixtures.size();
    const auto par = io::add_fixture_type(show, "par", demo, gobo_dir);  // a type the demo lacks
    ASSERT_TRUE(par) << par.error().message;
    edit(plan_add(show.rig, {.type = *par, .count = 3, .universe = 3}));
    commit();
    const std::vector<std::size_t> pars{demo_fixtures, demo_fixtures + 1, demo_fixtures + 2};
    edit(plan_hang(show.rig, pars, {-1.5f, 2.5f, 6.4f}, {1.5f, 2.5f, 6.4f}));
    commit();
    show.fixture_states[pars[1]].dimmer = 0.8f;
    show.fixture_states[pars[1]].color = {1.0f, 0.5f, 0.25f};
    commit();
    const std::vector<std::size_t> first{0};
    edit(plan_patch(show.rig, first, {.universe = 4, .address = 1, .name = "Key"}));
    commit();
    const std::vector<std::size_t> two{3, 10};  // 104 (in cues) and 113
    edit(plan_delete(show.rig, two));
    commit();
    ASSERT_EQ(saves.size(), 6u);
    ASSERT_EQ(show.type_refs.size(), 6u);
    EXPECT_EQ(show.type_refs.back().name, "par");

    for (std::size_t k = saves.size() - 1; k-- > 0;) {
        const auto undone = history.undo();
        ASSERT_TRUE(undone) << "undo to state " << k;
        restore(*undone, show, cues);
        EXPECT_EQ(saved(), saves[k]) << "undo to state " << k;
    }
    EXPECT_FALSE(history.undo());
    for (std::size_t k = 1; k < saves.size(); ++k) {
        const auto redone = history.redo();
        ASSERT_TRUE(redone) << "redo to state " << k;
        restore(*redone, show, cues);
        EXPECT_EQ(saved(), saves[k]) << "redo to state " << k;
    }
    EXPECT_FALSE(history.redo());
}

// The cue file is written relative to where the show is saved.
TEST_F(ShowWriteTest, TheCueFileIsRelativeToTheSavedFile) {
    Show show = load(write_show(two_fixtures));
    EXPECT_EQ(show.cues, dir() / "cues/main.json");
    const auto cues_line = [](const std::string& text) {
        const std::size_t at = text.find("\"cues\": ");
        return text.substr(at, text.find('\n', at) - at);
    };
    EXPECT_EQ(cues_line(io::show_to_json(show, dir() / "cues/show.json")), "\"cues\": \"main.json\",");
    EXPECT_EQ(cues_line(io::show_to_json(show, dir() / "other/show.json")), "\"cues\": \"../cues/main.json\",");
}

// ---------------------------------------------------------------------------------------------
// The look fields a saved look needs

TEST_F(ShowWriteTest, WheelFieldsOfAWheelTheTypeLacksAreRefused) {
    std::string text = two_fixtures;
    const std::string at = "\"mounting\": [180, 0, 0]";
    for (const char* field : {"gobo2_rotation", "gobo2_spin_rpm", "gobo2_shake_hz", "prism_rotation"}) {
        std::string show = text;
        show.replace(show.find(at), at.size(), at + ", \"look\": {\"" + std::string(field) + "\": 5}");
        const std::string wheel = std::string(field).starts_with("prism") ? "prism wheel" : "second gobo wheel";
        EXPECT_EQ(load_error(show),
                  show_path() + ": rig.fixtures[1].look." + field + ": fixture type \"spot\" has no " + wheel);
    }
}

TEST_F(ShowWriteTest, ShutterAndWheelWithFilter) {
    EXPECT_EQ(load_error(with_profile_look(R"({"shutter": "half"})")),
              show_path() +
                  ": rig.fixtures[0].look.shutter: expected \"open\", \"closed\" or \"strobe\", got \"half\"");
    EXPECT_EQ(load_error(with_profile_look(R"({"color": {"wheel": "Green"}})")),
              show_path() + ": rig.fixtures[0].look.color: missing field \"filter\"");

    const Show show = load(write_show(with_profile_look(
        R"({"shutter": "closed", "strobe_hz": 5, "color": {"wheel": "Green", "filter": [0.5, 0.25, 1]}, "gobo1": 2, "gobo1_shake_hz": 4})")));
    const FixtureState& s = show.fixture_states[0];
    EXPECT_EQ(s.shutter, ShutterMode::closed);
    EXPECT_EQ(s.strobe_hz, 5.0f);
    EXPECT_EQ(s.color_slot, 3);
    EXPECT_EQ(s.color, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(s.gobos[0].slot, 2);
    EXPECT_EQ(s.gobos[0].shake_hz, 4.0f);
}

// A value equal to a bound that a float cannot hold exactly (the beam's fixed 3.8 deg) is in
// range: it is compared as the float it becomes.
TEST_F(ShowWriteTest, AValueAtAFloatBoundIsInRange) {
    const Show show = load(write_show(R"({"venue": "venue.json", "rig": {"fixture_types": {"beam": "beam_190"},
        "fixtures": [{"number": 1, "name": "B", "type": "beam", "address": 1, "look": {"zoom": 3.8}}]}})"));
    ASSERT_EQ(show.fixture_states.size(), 1u);
    EXPECT_EQ(show.fixture_states[0].zoom_deg, 3.8f);
    EXPECT_EQ(load_error(R"({"venue": "venue.json", "rig": {"fixture_types": {"beam": "beam_190"},
        "fixtures": [{"number": 1, "name": "B", "type": "beam", "address": 1, "look": {"zoom": 3.81}}]}})"),
              show_path() + ": rig.fixtures[0].look.zoom: 3.81 is out of range [3.8, 3.8]");
}

// ---------------------------------------------------------------------------------------------
// Saving atomically, autosave and recovery

TEST_F(ShowWriteTest, AFailedSaveLeavesTheOldFileAndNoTemporary) {
    const fs::path file = write_show(two_fixtures);
    Show show = load(file);
    const std::string old = read_text(file);
    show.exposure_ev100 = 9.0f;
    // A folder the saving user may not write to (root may write anywhere: the child drops to
    // nobody first). The child reports whether the message was exactly the expected one.
    const std::string expected = file.string() + ": cannot save: create temporary: " + std::strerror(EACCES);
    ::chmod(dir().c_str(), 0555);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(100);
        auto saved = io::save_show(file, show);
        ::_exit(saved ? 2 : saved.error().message == expected ? 0 : 3);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ::chmod(dir().c_str(), 0755);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "2: the save succeeded; 3: another message than " << expected;
    EXPECT_EQ(read_text(file), old);
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"show.json", "venue.json"}));
}

TEST_F(ShowWriteTest, ASaveOverADirectoryFailsAndLeavesIt) {
    Show show = load(write_show(two_fixtures));
    write_text(dir() / "taken.json" / "keep.txt", "precious");
    auto saved = io::save_show(dir() / "taken.json", show);
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().message,
              (dir() / "taken.json").string() + ": cannot save: rename: " + std::strerror(EISDIR));
    EXPECT_EQ(read_text(dir() / "taken.json" / "keep.txt"), "precious");
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"show.json", "taken.json", "venue.json"}));
}

TEST_F(ShowWriteTest, AutosaveBesideTheFileIsOfferedRecoveredAndDiscarded) {
    const fs::path file = write_show(two_fixtures);
    Show show = load(file);
    const std::string saved = read_text(file);
    set_every_field(show);
    EXPECT_EQ(io::newer_autosave(file), std::nullopt);
    ASSERT_TRUE(io::autosave_show(file, show));
    const fs::path autosave = dir() / "show.json.autosave";
    EXPECT_EQ(io::autosave_path(file), autosave);
    // Timestamps set outright: file systems with coarse clocks could make them equal.
    fs::last_write_time(file, fs::last_write_time(autosave) - std::chrono::seconds(10));
    ASSERT_EQ(io::newer_autosave(file), autosave);
    EXPECT_EQ(read_text(file), saved);  // the file itself is untouched

    const Show recovered = load(*io::newer_autosave(file));
    expect_same_show(show, recovered);  // the cue file too: the autosave is in the same folder
    ASSERT_TRUE(io::save_show(file, recovered));
    ASSERT_TRUE(io::discard_autosave(file));
    EXPECT_EQ(io::newer_autosave(file), std::nullopt);
    EXPECT_EQ(list_dir(dir()), (std::vector<std::string>{"show.json", "venue.json"}));
    EXPECT_EQ(read_text(file), io::show_to_json(show, file));
}

TEST_F(ShowWriteTest, AnOlderAutosaveIsNotOffered) {
    const fs::path file = write_show(two_fixtures);
    const Show show = load(file);
    ASSERT_TRUE(io::autosave_show(file, show));
    fs::last_write_time(io::autosave_path(file), fs::last_write_time(file) - std::chrono::seconds(10));
    EXPECT_EQ(io::newer_autosave(file), std::nullopt);
}
