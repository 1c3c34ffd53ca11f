// Cue files with effects (docs/cue-format.md, "Effects"): every field read, written back as it was
// (load -> save -> load exact, save stable), files without effects unchanged, and each refusal the
// one line naming the file, the JSON path and the value.
#include <gtest/gtest.h>

#include <string>

#include "previs/core/preset.hpp"
#include "previs/io/cue_file.hpp"

#include "temp_dir_test.hpp"
#include "test_files.hpp"

namespace previs {
namespace {

// 101 and 102: heads with a gobo wheel of three gobos; 301: a three-cell batten.
Rig rig() {
    Rig r;
    FixtureType head;
    head.name = "Head";
    Wheel gobos;
    gobos.slots.resize(4);
    head.gobo_wheels.push_back(gobos);
    FixtureType batten;
    batten.name = "Batten";
    batten.cells.resize(3);
    r.types = {head, batten};
    for (const int n : {101, 102}) r.fixtures.push_back(Fixture{n, "Head", 0, "Basic", 1, 1 + (n - 101) * 10, {}, {}});
    r.fixtures.push_back(Fixture{301, "Batten", 1, "Basic", 1, 100, {}, {}});
    return r;
}

class CueEffectFile : public test::TempDirTest {
protected:
    CueEffectFile() : TempDirTest("previs-cue-effects-") {}
    std::filesystem::path write(const std::string& cues) {
        const auto file = dir() / "cues.json";
        test::write_text(file, "{\"version\": 1, \"cues\": [" + cues + "]}");
        return file;
    }
    std::string refusal(const std::string& cue) {
        const auto list = io::load_cues(write(cue), rig());
        return list ? "(loaded)" : list.error().message;
    }
};

const std::string kTwoEffects =
    R"({"number": "1", "fixtures": {},
        "effects": [
          {"number": 1, "name": "ballyhoo", "shape": "circle", "rate": 0.5, "size": 20, "height": 10, "phase": 45,
           "spread": 360, "wings": 2, "direction": "bounce", "fade_in": 2, "fade_out": 1, "members": [102, 101]},
          {"number": 2, "param": "Dimmer", "waveform": "square", "duty": 0.25, "rate": 2, "size": 0.5,
           "blocks": 2, "groups": 3, "members": ["301.2", 101]},
          {"number": 3, "param": "Gobo1", "waveform": "steps", "steps": [1, 2, 3], "members": [101]},
          {"number": 4, "param": "Color", "waveform": "steps", "steps": [[1, 0, 0], [0, 0.5, 1]], "members": [102]},
          {"number": 5, "shape": "line", "space": "metres", "around": [0, 2, 0.5], "size": 3, "rate": 0.2,
           "members": [101, 102]}
        ]},
       {"number": "2", "stop_effects": [2, 5]})";

TEST_F(CueEffectFile, EveryFieldIsRead) {
    const auto list = io::load_cues(write(kTwoEffects), rig());
    ASSERT_TRUE(list) << list.error().message;
    ASSERT_EQ(list->cues.size(), 2u);
    const std::vector<Effect>& e = list->cues[0].effects;
    ASSERT_EQ(e.size(), 5u);
    EXPECT_EQ(e[0].number, 1);
    EXPECT_EQ(e[0].name, "ballyhoo");
    EXPECT_EQ(e[0].shape, Shape::circle);
    EXPECT_EQ(e[0].rate_hz, 0.5);
    EXPECT_EQ(e[0].size, 20.0f);
    EXPECT_EQ(e[0].height, 10.0f);
    EXPECT_EQ(e[0].phase_deg, 45.0);
    EXPECT_EQ(e[0].spread_deg, 360.0);
    EXPECT_EQ(e[0].wings, 2);
    EXPECT_EQ(e[0].direction, Direction::bounce);
    EXPECT_EQ(e[0].fade_in_s, 2.0);
    EXPECT_EQ(e[0].fade_out_s, 1.0);
    EXPECT_EQ(e[0].members, (std::vector<CellRef>{{1, std::nullopt}, {0, std::nullopt}}));  // as given
    EXPECT_EQ(e[1].param, Param::Dimmer);
    EXPECT_EQ(e[1].waveform, Waveform::square);
    EXPECT_EQ(e[1].duty, 0.25f);
    EXPECT_EQ(e[1].blocks, 2);
    EXPECT_EQ(e[1].groups, 3);
    EXPECT_EQ(e[1].members, (std::vector<CellRef>{{2, 1}, {0, std::nullopt}}));
    EXPECT_EQ(e[2].steps, (std::vector<float>{1, 2, 3}));
    EXPECT_EQ(e[3].colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 0.5f, 1}}));
    EXPECT_EQ(e[4].space, ShapeSpace::metres);
    EXPECT_EQ(e[4].around, glm::vec3(0, 2, 0.5f));
    EXPECT_EQ(list->cues[1].stop_effects, (std::vector<int>{2, 5}));
    EXPECT_TRUE(list->cues[1].effects.empty());
}

TEST_F(CueEffectFile, WrittenBackAsItWas) {
    const auto list = io::load_cues(write(kTwoEffects), rig());
    ASSERT_TRUE(list) << list.error().message;
    const std::string text = io::cues_to_json(*list, rig());
    EXPECT_EQ(text,
              R"({
  "version": 1,
  "mode": "tracking",
  "move_in_black": false,
  "back_fade": 1,
  "cues": [
    {"number": "1", "label": "", "fade": 3, "delay": 0,
     "fixtures": {},
     "effects": [
       {"number": 1, "name": "ballyhoo", "shape": "circle", "rate": 0.5, "size": 20, "height": 10, "phase": 45, "spread": 360, "wings": 2, "direction": "bounce", "fade_in": 2, "fade_out": 1, "members": [102, 101]},
       {"number": 2, "param": "Dimmer", "waveform": "square", "duty": 0.25, "rate": 2, "size": 0.5, "blocks": 2, "groups": 3, "members": ["301.2", 101]},
       {"number": 3, "param": "Gobo1", "waveform": "steps", "steps": [1, 2, 3], "rate": 1, "size": 1, "members": [101]},
       {"number": 4, "param": "Color", "waveform": "steps", "steps": [[1, 0, 0], [0, 0.5, 1]], "rate": 1, "size": 1, "members": [102]},
       {"number": 5, "shape": "line", "rate": 0.2, "size": 3, "space": "metres", "around": [0, 2, 0.5], "members": [101, 102]}
     ]},
    {"number": "2", "label": "", "fade": 3, "delay": 0,
     "fixtures": {},
     "stop_effects": [2, 5]}
  ]
}
)");
    const auto file = dir() / "saved.json";
    ASSERT_TRUE(io::save_cues(file, *list, rig()));
    const auto again = io::load_cues(file, rig());
    ASSERT_TRUE(again) << again.error().message;
    EXPECT_EQ(*again, *list);
    EXPECT_EQ(io::cues_to_json(*again, rig()), text);
}

TEST_F(CueEffectFile, AFileWithoutEffectsIsWrittenWithout) {
    const auto list = io::load_cues(write(R"({"number": "1", "fixtures": {"101": {"Dimmer": 1}}})"), rig());
    ASSERT_TRUE(list) << list.error().message;
    EXPECT_TRUE(list->cues[0].effects.empty());
    EXPECT_TRUE(list->cues[0].stop_effects.empty());
    EXPECT_EQ(io::cues_to_json(*list, rig()).find("effects"), std::string::npos);
}

TEST_F(CueEffectFile, RefusalsNameThePathAndTheValue) {
    const std::string f = (dir() / "cues.json").string() + ": ";
    const auto effect = [](const std::string& fields) {
        return R"({"number": "1", "effects": [{"number": 1, )" + fields + "}]}";
    };
    EXPECT_EQ(refusal(effect(R"("shape": "circle")")), f + "cues[0].effects[0]: missing field \"members\"");
    EXPECT_EQ(refusal(effect(R"("members": [101])")),
              f + "cues[0].effects[0]: give \"shape\" (circle, figure8, line) or \"param\" (a waveform's attribute)");
    EXPECT_EQ(refusal(effect(R"("shape": "square", "members": [101])")),
              f + "cues[0].effects[0].shape: unknown \"square\"; expected one of circle, figure8, line");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "rate": 0, "members": [101])")),
              f + "cues[0].effects[0].rate: 0 is out of range (0, 100]");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "size": 2000, "members": [101])")),
              f + "cues[0].effects[0].size: 2000 is out of range [-1000, 1000]");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "wings": 0, "members": [101])")),
              f + "cues[0].effects[0].wings: 0 is out of range [1, 1000]");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "fade_in": -1, "members": [101])")),
              f + "cues[0].effects[0].fade_in: -1 is negative (times are seconds, >= 0)");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "members": [999])")),
              f + "cues[0].effects[0].members[0]: no fixture 999 in the rig");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "members": ["301.4"])")),
              f + "cues[0].effects[0].members[0]: fixture 301 has no cell 4 (cells 1-3)");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "members": [101, 101])")),
              f + "cues[0].effects[0].members[1]: 101 is a member twice");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "members": ["101-102"])")),
              f + "cues[0].effects[0].members[0]: \"101-102\" is not one fixture or cell");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "members": [])")),
              f + "cues[0].effects[0].members: expected 1 to 100000 members");
    EXPECT_EQ(refusal(effect(R"("param": "Shutter1", "members": [101])")),
              f + "cues[0].effects[0].param: unknown attribute \"Shutter1\" for an effect (a level, an angle, a "
                  "wheel slot or Color)");
    EXPECT_EQ(refusal(effect(R"("param": "Gobo1", "members": [101])")),
              f + "cues[0].effects[0].param: \"Gobo1\" takes only \"waveform\": \"steps\"");
    EXPECT_EQ(refusal(effect(R"("param": "Dimmer", "waveform": "steps", "members": [101])")),
              f + "cues[0].effects[0]: steps need \"steps\": [...]");
    EXPECT_EQ(refusal(effect(R"("param": "Dimmer", "waveform": "steps", "steps": [], "members": [101])")),
              f + "cues[0].effects[0].steps: 0 steps; expected 1 to 256");
    EXPECT_EQ(refusal(effect(R"("param": "Dimmer", "height": 1, "members": [101])")),
              f + "cues[0].effects[0]: a waveform takes no \"space\", \"around\", \"around_preset\" or \"height\"");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "around_preset": 3, "members": [101])")),
              f + "cues[0].effects[0].around_preset: no position preset 3 in the show");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "around": [0, 0, 0], "members": [101])")),
              f + "cues[0].effects[0]: \"around\" needs \"space\": \"metres\"");
    EXPECT_EQ(refusal(effect(R"("shape": "circle", "spin": 3, "members": [101])")),
              f + "cues[0].effects[0]: unknown field \"spin\"");
    EXPECT_EQ(refusal(R"({"number": "1", "effects": [{"number": 1, "shape": "line", "members": [101]},
                                                     {"number": 1, "shape": "line", "members": [102]}]})"),
              f + "cues[0].effects[1].number: effect 1 is started twice by this cue");
    EXPECT_EQ(refusal(R"({"number": "1", "stop_effects": [0]})"),
              f + "cues[0].stop_effects[0]: 0 is out of range [1, 9999]");
}

// An effect around a position preset keeps its reference through load and save.
TEST_F(CueEffectFile, AnEffectAroundAPositionPresetKeepsItsReference) {
    const std::vector<Preset> presets{Preset{.feature = Feature::position, .number = 3, .point = glm::vec3(0, 2, 0)}};
    const auto file = write(R"({"number": "1", "effects": [{"number": 1, "shape": "circle", "space": "metres",
                                "around": [0, 0, 0], "around_preset": 3, "members": [101, 102]}]})");
    const auto list = io::load_cues(file, rig(), presets);
    ASSERT_TRUE(list) << list.error().message;
    EXPECT_EQ(list->cues[0].effects[0].around_preset, 3);
    const auto saved = dir() / "saved.json";
    ASSERT_TRUE(io::save_cues(saved, *list, rig()));
    const auto again = io::load_cues(saved, rig(), presets);
    ASSERT_TRUE(again) << again.error().message;
    EXPECT_EQ(*again, *list);
}

}  // namespace
}  // namespace previs
