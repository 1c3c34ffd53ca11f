// An effect as a command line gives it: the words after "effect" ("circle size 20 rate 0.5
// spread 360", "sine Dimmer size 0.5 rate 120 bpm", "steps Dimmer 0,1,0.5 rate 2"). The selection
// the effect runs on is the command line's business (Effect::members stays empty here).
//
// Grammar (words in any order after the first one or two):
//   circle | figure8 | line                  a shape on pan and tilt (degrees unless `metres`)
//   sine | triangle | square | ramp_up | ramp_down  ATTRIBUTE        a waveform on ATTRIBUTE
//   steps ATTRIBUTE V,V,...                  absolute steps (Color: R,G,B words, one a step)
//   size N  height N  rate N [hz | bpm]  duty PERCENT  phase DEG  spread DEG
//   blocks N  groups N  wings N  forward | reverse | bounce
//   fade S (in and out)  fade in S  fade out S
//   metres around X,Y,Z  degrees  number N  name WORD
// ATTRIBUTE is a parameter's name, in any case (dimmer, Zoom, Gobo1). Every refusal is one line
// naming the word it could not take: `effect: "blob" is not a shape or a waveform (...)`.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "previs/core/effect.hpp"
#include "previs/core/result.hpp"

namespace previs {

Result<Effect> parse_effect(std::span<const std::string_view> words);

// The words that give `e` back (members aside): "circle size 20 rate 0.5 spread 360 number 2",
// only what differs from the defaults after the shape or waveform; what the window lists.
std::string effect_words(const Effect& e);

}  // namespace previs
