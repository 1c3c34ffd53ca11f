// The window's moving-head controls: the fixture list (select several, by number or by clicking
// a fixture in the viewport), attribute controls for the selection, a gobo picker with
// thumbnails, and "aim at" a clicked point on stage. Changes go into the stage's programmer (on
// top of the network and playback until cleared); pan and tilt then move at the fixtures' speeds.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "previs/core/command_line.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/raycast.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::app {

struct FixturePanelState {
    // In the order it was made (typed, clicked, ctrl+clicked): fans and effects follow it.
    std::vector<CellRef> selection;
    std::string select_numbers;            // "101 thru 104", "101-104, 201"
    std::string select_refusal;            // why the numbers typed selected nothing
    bool aiming = false;                   // the next click on stage aims the selection there
    AimShape aim_shape = AimShape::point;  // point: one click; line, area: two (aim_first, then the end)
    std::optional<glm::vec3> aim_first;    // a line's or an area's first click
    FanCommand fan{.param = Param::Pan, .from = -30.0f, .to = 30.0f};
    std::string programmer_message;       // what the last fan or aim did, or why not
    bool instant_moves = false;           // pan and tilt jump instead of moving at the fixtures' speeds
    std::vector<gl::Texture> thumbnails;  // per show gobo
};

void prepare_fixture_panel(FixturePanelState& state, const Show& show);
// Inside a window the caller opened.
void fixture_panel(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state);

// A click in the viewport along `ray`: aims the selection at the stage point it meets when
// aiming (with a line or an area, each fixture at its own point between this click and the one
// before: previs::program), else selects the fixture it meets (adding to the end of the selection
// with `add`). Returns whether it used the click.
bool fixture_click(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state, const Ray& ray, bool add);

// Selects what `text` names ("101 thru 104", "101-104, 201", "+ 105"); how many members, or why
// not (previs::typed_selection), changing nothing then.
Result<std::size_t> select_fixtures(const Show& show, FixturePanelState& state, std::string_view text);

// Per rig fixture, whether the selection holds it or one of its cells (for highlighting).
std::vector<bool> selected_flags(const FixturePanelState& state, std::size_t fixtures);

}  // namespace previs::app
