// previs::io: a show's groups and presets read and written back (fixtures by number, cells as
// "N.k", types by the show's name for them, a position preset's points), a cue file's references
// to presets read as the presets' values and written back unchanged, and the refusals with their
// exact lines. Needs no GL; files go to a fresh temp folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "previs/io/cue_file.hpp"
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

const char* minimal_venue = R"({
  "objects": [ { "name": "deck", "type": "box", "size": [4, 4, 1] } ],
  "cameras": [ { "name": "foh", "position": [0, -10, 3], "target": [0, 0, 1] } ]
})";

// A profile 101 and a spot 7, with group 2 and position 3, colour 1 and intensity 4.
const std::string rig_part = R"({"venue": "venue.json", "cues": "cues.json",
  "rig": {"fixture_types": {"spot": "spot_60", "profile": "profile_1200"},
          "fixtures": [
            {"number": 101, "name": "Profile 1", "type": "profile", "mode": "Basic", "universe": 2, "address": 11,
             "position": [0, 0, 5]},
            {"number": 7, "name": "Spot 1", "type": "spot", "address": 1, "position": [2, 0, 5]}]})";

const std::string pools = R"(,
  "groups": [
    {"number": 2, "name": "All", "members": [7, 101]},
    {"number": 5, "members": []}
  ],
  "presets": [
    {"feature": "intensity", "number": 4,
     "types": {
       "spot": {"Dimmer": 0.5}
     }},
    {"feature": "position", "number": 3, "name": "Floor", "point": [0, 0, 0],
     "fixtures": {
       "101": {"Pan": 30, "Tilt": -20}
     }},
    {"feature": "color", "number": 1,
     "fixtures": {
       "7": {"Color": {"wheel": 2}}
     }}
  ]
}
)";

class PresetFileTest : public test::TempDirTest {
protected:
    PresetFileTest() : TempDirTest("previs-preset-file-") {}

    fs::path write_show(const std::string& text) {
        write_text(dir() / "venue.json", minimal_venue);
        write_text(dir() / "show.json", text);
        return dir() / "show.json";
    }
    std::string show_path() const { return (dir() / "show.json").string(); }
    std::string load_error(const std::string& text) {
        auto show = io::load_show(write_show(text), gobo_dir);
        return show ? "loaded" : show.error().message;
    }
    Show show() {
        auto show = io::load_show(write_show(rig_part + pools), gobo_dir);
        EXPECT_TRUE(show) << show.error().message;
        return show ? std::move(*show) : Show{};
    }
};

TEST_F(PresetFileTest, GroupsAndPresetsAreReadAndWrittenBack) {
    const Show s = show();
    ASSERT_EQ(s.groups.size(), 2u);
    EXPECT_EQ(s.groups[0], (Group{2, "All", {{1}, {0}}}));  // 7 then 101, as given
    EXPECT_EQ(s.groups[1], (Group{5, "", {}}));
    ASSERT_EQ(s.presets.size(), 3u);  // by feature, then number
    EXPECT_EQ(s.presets[0].feature, Feature::intensity);
    EXPECT_EQ(s.presets[1].feature, Feature::position);
    EXPECT_EQ(s.presets[1].point, glm::vec3(0.0f));
    ASSERT_EQ(s.presets[1].fixtures.size(), 1u);
    EXPECT_EQ(s.presets[1].fixtures[0].value.values.pan_deg, 30.0f);
    EXPECT_EQ(s.presets[1].fixtures[0].value.values.tilt_deg, -20.0f);
    // Intensity 4's type value serves 7, the spot, and not 101.
    EXPECT_EQ(preset_values(s.presets[0], s.rig, 1)->values.dimmer, 0.5f);
    EXPECT_FALSE(preset_values(s.presets[0], s.rig, 0));
    // Colour 1's wheel slot 2, with the slot's colour.
    EXPECT_EQ(s.presets[2].fixtures[0].value.values.color_slot, 2);

    const std::string text = io::show_to_json(s, dir() / "show.json");
    const auto at = text.find(",\n  \"groups\"");
    ASSERT_NE(at, std::string::npos) << text;
    EXPECT_EQ(text.substr(at), pools);
    // Saved and read again: the same bytes.
    ASSERT_TRUE(io::save_show(dir() / "again.json", s));
    auto again = io::load_show(dir() / "again.json", gobo_dir);
    ASSERT_TRUE(again) << again.error().message;
    EXPECT_EQ(again->groups, s.groups);
    EXPECT_EQ(again->presets, s.presets);
    EXPECT_EQ(io::show_to_json(*again, dir() / "again.json"), read_text(dir() / "again.json"));
}

TEST_F(PresetFileTest, ABadGroupOrPresetIsRefusedWithOneLine) {
    const auto with = [&](const std::string& part) { return rig_part + ",\n" + part + "}"; };
    EXPECT_EQ(load_error(with(R"("groups": [{"number": 2, "members": [7, 108]}])")),
              show_path() + ": groups[0].members[1]: no fixture 108 in the rig");
    EXPECT_EQ(load_error(with(R"("groups": [{"number": 2, "members": ["7.3"]}])")),
              show_path() + ": groups[0].members[0]: fixture 7 has no cells");
    EXPECT_EQ(load_error(with(R"("groups": [{"number": 2}, {"number": 2}])")),
              show_path() + ": groups[1].number: group 2 is given twice (as groups[0])");
    EXPECT_EQ(load_error(with(R"("presets": [{"feature": "gobo", "number": 1}])")),
              show_path() +
                  ": presets[0].feature: unknown feature \"gobo\" (intensity, position, color, beam or focus)");
    EXPECT_EQ(load_error(with(R"("presets": [{"feature": "color", "number": 1, "fixtures": {"101": {"Pan": 3}}}])")),
              show_path() + ": presets[0].fixtures.101.Pan: not a color attribute; expected one of Color");
    EXPECT_EQ(load_error(
                  with(R"("presets": [{"feature": "position", "number": 1, "fixtures": {"7": {"Tilt": 200}}}])")),
              show_path() + ": presets[0].fixtures.7.Tilt: 200 is out of range [-135, 135]");
    EXPECT_EQ(load_error(
                  with(R"("presets": [{"feature": "color", "number": 1, "types": {"wash": {"Color": [1, 0, 0]}}}])")),
              show_path() + ": presets[0].types.wash: unknown fixture type \"wash\" (not in rig.fixture_types)");
}

TEST_F(PresetFileTest, ACueFilesReferencesTakeThePresetsValuesAndAreWrittenBackUnchanged) {
    const Show s = show();
    const std::string cues = R"({
  "version": 1,
  "mode": "tracking",
  "move_in_black": false,
  "back_fade": 1,
  "cues": [
    {"number": "1", "label": "Floor", "fade": 3, "delay": 0,
     "fixtures": {
       "101": {"presets": {"position": 3}, "Dimmer": 1},
       "7": {"presets": {"intensity": 4, "position": 3, "color": 1}}
     }}
  ]
}
)";
    write_text(dir() / "cues.json", cues);
    auto list = io::load_cues(dir() / "cues.json", s.rig, s.presets);
    ASSERT_TRUE(list) << list.error().message;
    const CueFixture& profile = list->cues[0].fixtures[0];
    EXPECT_EQ(profile.params, param_bit(Param::Pan) | param_bit(Param::Tilt) | param_bit(Param::Dimmer));
    EXPECT_EQ(profile.values.pan_deg, 30.0f);  // its own value in position 3
    EXPECT_EQ(profile.values.tilt_deg, -20.0f);
    const CueFixture& spot = list->cues[0].fixtures[1];
    EXPECT_EQ(spot.values.dimmer, 0.5f);  // intensity 4's value for its type
    EXPECT_EQ(spot.values.color_slot, 2);
    // Position 3's point for all: 2 m beside it, 5 m down.
    EXPECT_NEAR(std::abs(spot.values.tilt_deg), 21.8014f, 1e-3f);
    EXPECT_EQ(io::cues_to_json(*list, s.rig), cues);
}

TEST_F(PresetFileTest, ACueListReferringToAPresetTheShowLacksIsRefused) {
    const Show s = show();
    write_text(dir() / "cues.json", R"({"version": 1, "cues": [{"number": 1, "fixtures": {
        "7": {"presets": {"position": 9}}}}]})");
    auto list = io::load_cues(dir() / "cues.json", s.rig, s.presets);
    ASSERT_FALSE(list);
    EXPECT_EQ(list.error().message, (dir() / "cues.json").string() +
                                        ": cues[0].fixtures.7.presets.position: no position preset 9 in the show");
    write_text(dir() / "cues.json", R"({"version": 1, "cues": [{"number": 1, "fixtures": {
        "7": {"presets": {"position": 3}, "Pan": 10}}}]})");
    list = io::load_cues(dir() / "cues.json", s.rig, s.presets);
    ASSERT_FALSE(list);
    EXPECT_EQ(list.error().message, (dir() / "cues.json").string() +
                                        ": cues[0].fixtures.7.Pan: given with position preset 3 (a feature comes "
                                        "from a preset or from values)");
}

}  // namespace
