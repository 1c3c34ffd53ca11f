// The review page `previs stills` writes beside its stills (index.html): per cue its number, label
// and times, its stills and the rig's key values there. Self-contained (inline CSS, no scripts,
// images by relative name) and free of dates and paths of the run, so equal inputs give equal files.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "previs/core/cue.hpp"
#include "previs/core/param.hpp"
#include "previs/core/show.hpp"

namespace previs::io {

// One fixture's row at a cue: its state and the names of the wheel slots it uses.
struct ReviewFixture {
    int number = 0;
    std::string name;
    bool from_cues = false;  // playback holds some of its parameters; else it shows the show's look
    FixtureState state;
    std::string color_slot;  // colour wheel slot name; empty: none (CMY or RGB only)
    std::string gobos[2];    // gobo wheel slot names; empty: no such wheel
    std::string prism;       // prism slot name; empty: no prism wheel
    bool hazer = false;      // its level is its haze output and fan, not a dimmer
};

// The rows at a cue: every fixture playback holds, and the others only where they are lit, or a
// hazer hazing (a dark fixture no cue touches says nothing about the cue).
std::vector<ReviewFixture> review_fixtures(const Show& show, std::span<const FixtureState> states,
                                           std::span<const ParamSet> held);

struct ReviewStill {
    std::string camera;
    std::string file;  // beside index.html
};

struct ReviewCue {
    Cue cue;  // number, label and times (its recorded values are not shown: the rows are the result)
    // The show's look instead of a cue (stills of a show without a cue list): no number, no times.
    bool look = false;
    std::vector<ReviewStill> stills;
    std::vector<ReviewFixture> fixtures;
};

struct ReviewPage {
    std::string show;      // the show file as named on the command line
    std::string cue_file;  // the same for the cue file; empty: none (the page shows the show's look)
    glm::ivec2 size{0};
    std::vector<std::string> cameras;
    std::vector<ReviewCue> cues;
    std::size_t asked = 0;  // cues asked for; more than cues.size() when the run was stopped
};

std::string review_page_html(const ReviewPage& page);

// Text safe in HTML content and in quoted attributes.
std::string html_escape(std::string_view text);

}  // namespace previs::io
