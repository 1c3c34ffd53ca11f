// parse_effect: the words after "effect" on a command line, each form once, and every refusal as
// the one exact line it is.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "previs/core/effect_syntax.hpp"

namespace previs {
namespace {

Result<Effect> parse(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> owned;
    for (std::string w; in >> w;) owned.push_back(w);
    std::vector<std::string_view> words(owned.begin(), owned.end());
    return parse_effect(words);
}

std::string refusal(const std::string& line) {
    const auto e = parse(line);
    return e ? "(taken)" : e.error().message;
}

TEST(EffectSyntax, ACircleWithSizeRateAndSpread) {
    const auto e = parse("circle size 20 rate 0.5 spread 360");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->shape, Shape::circle);
    EXPECT_EQ(e->size, 20.0f);
    EXPECT_EQ(e->rate_hz, 0.5);
    EXPECT_EQ(e->spread_deg, 360.0);
    EXPECT_EQ(e->space, ShapeSpace::degrees);
    EXPECT_TRUE(e->members.empty());
}

TEST(EffectSyntax, ASineInBpm) {
    const auto e = parse("sine dimmer size 0.5 rate 120 bpm");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->shape, Shape::none);
    EXPECT_EQ(e->param, Param::Dimmer);
    EXPECT_EQ(e->waveform, Waveform::sine);
    EXPECT_EQ(e->rate_hz, 2.0);
    EXPECT_EQ(e->size, 0.5f);
}

TEST(EffectSyntax, SquareDutyStepsAndDivisions) {
    auto e = parse("square Dimmer duty 25 rate 2 hz");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->duty, 0.25f);
    EXPECT_EQ(e->rate_hz, 2.0);
    e = parse("steps Dimmer 0,1,0.5 blocks 2 groups 3 wings 2 fade 1");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->steps, (std::vector<float>{0.0f, 1.0f, 0.5f}));
    EXPECT_EQ(e->blocks, 2);
    EXPECT_EQ(e->groups, 3);
    EXPECT_EQ(e->wings, 2);
    EXPECT_EQ(e->fade_in_s, 1.0);
    EXPECT_EQ(e->fade_out_s, 1.0);
    e = parse("steps Color 1,0,0 0,0,1 rate 1 fade in 2 fade out 0.5 bounce");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->colours, (std::vector<glm::vec3>{{1, 0, 0}, {0, 0, 1}}));
    EXPECT_EQ(e->fade_in_s, 2.0);
    EXPECT_EQ(e->fade_out_s, 0.5);
    EXPECT_EQ(e->direction, Direction::bounce);
    e = parse("steps Gobo1 1,2,3");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->param, Param::Gobo1);
}

TEST(EffectSyntax, ShapesInMetresAroundAPoint) {
    const auto e = parse("figure8 metres around 0,2,0 size 1.5 height 0.5 phase 90 reverse number 3 name ballyhoo");
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_EQ(e->shape, Shape::figure8);
    EXPECT_EQ(e->space, ShapeSpace::metres);
    EXPECT_EQ(e->around, glm::vec3(0, 2, 0));
    EXPECT_EQ(e->size, 1.5f);
    EXPECT_EQ(e->height, 0.5f);
    EXPECT_EQ(e->phase_deg, 90.0);
    EXPECT_EQ(e->direction, Direction::reverse);
    EXPECT_EQ(e->number, 3);
    EXPECT_EQ(e->name, "ballyhoo");
    EXPECT_TRUE(parse("line size 10"));
}

TEST(EffectSyntax, RefusalsNameTheWord) {
    EXPECT_EQ(refusal(""),
              "effect: expected a shape (circle, figure8, line) or a waveform (sine, triangle, square, ramp_up, "
              "ramp_down, steps)");
    EXPECT_EQ(refusal("blob"),
              "effect: \"blob\" is not a shape (circle, figure8, line) or a waveform (sine, triangle, square, "
              "ramp_up, ramp_down, steps)");
    EXPECT_EQ(refusal("sine"), "effect: sine needs an attribute such as Dimmer after it");
    EXPECT_EQ(refusal("sine Brightness"), "effect: \"Brightness\" is not an attribute an effect can run on");
    EXPECT_EQ(refusal("sine Gobo1"), "effect: \"Gobo1\" takes steps only (steps Gobo1 ...)");
    EXPECT_EQ(refusal("circle size big"), "effect: \"big\" is not a number for size");
    EXPECT_EQ(refusal("circle size"), "effect: \"size\" needs a number after it");
    EXPECT_EQ(refusal("circle rate 0"), "effect: rate 0 is out of range (above 0, at most 100 Hz or 6000 bpm)");
    EXPECT_EQ(refusal("circle rate 7000 bpm"), "effect: \"7000\" is out of range for rate [0, 6000]");
    EXPECT_EQ(refusal("circle blocks 1.5"), "effect: \"1.5\" is not a whole number for blocks");
    EXPECT_EQ(refusal("circle wings 0"), "effect: \"0\" is out of range for wings [1, 1000]");
    EXPECT_EQ(refusal("circle duty 20"), "effect: \"duty\" is for a square waveform");
    EXPECT_EQ(refusal("sine Dimmer height 2"), "effect: \"height\" is for a shape (circle, figure8, line)");
    EXPECT_EQ(refusal("circle metres around 0,2"), "effect: \"0,2\" is not a point X,Y,Z in metres");
    EXPECT_EQ(refusal("steps Dimmer 0,,1"), "effect: \"0,,1\" is not a list of step values such as 0,1,0.5");
    EXPECT_EQ(refusal("steps Color 1,0"), "effect: \"1,0\" is not a colour step R,G,B (each 0..1)");
    EXPECT_EQ(refusal("circle wobble 3"),
              "effect: \"wobble\" is not a word an effect takes (size, height, rate, duty, phase, spread, blocks, "
              "groups, wings, forward, reverse, bounce, fade, metres, degrees, around, number, name)");
    EXPECT_EQ(refusal("circle around 0,2,0"),
              "effect: \"around\" takes preset N, or a point after metres (metres around X,Y,Z)");
    EXPECT_EQ(refusal("circle around preset 0"), "effect: \"0\" is out of range for around preset [1, 9999]");
    EXPECT_EQ(refusal("sine Dimmer around preset 2"), "effect: \"around\" is for a shape (circle, figure8, line)");
}

TEST(EffectSyntax, WordsGiveTheEffectBack) {
    for (const std::string line :
         {"circle size 20 rate 0.5 spread 360", "square Dimmer size 0.5 rate 2 duty 25 blocks 2 groups 3 wings 2",
          "steps Dimmer 0,1,0.5 fade 1", "steps Color 1,0,0 0,0.5,1 bounce fade in 2 fade out 0.5",
          "figure8 size 1.5 height 0.5 phase 90 reverse metres around 0,2,0 number 3 name ballyhoo",
          "circle size 0.5 metres around 0,0,0 around preset 3", "line size 10 around preset 2"}) {
        const auto e = parse(line);
        ASSERT_TRUE(e) << line << ": " << e.error().message;
        EXPECT_EQ(effect_words(*e), line);
    }
}

}  // namespace
}  // namespace previs
