// The window's moving-head controls: the fixture list (select several, by number or by clicking
// a fixture in the viewport), attribute controls for the selection, a gobo picker with
// thumbnails, and "aim at" a clicked point on stage. Changes go into the stage's programmer (on
// top of the network and playback until cleared); pan and tilt then move at the fixtures' speeds.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "previs/core/raycast.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"
#include "previs/render/gl_object.hpp"

namespace previs::app {

struct FixturePanelState {
    std::vector<bool> selected;           // per rig fixture
    std::string select_numbers;           // "101-104, 201"
    std::string select_refusal;           // why the numbers typed selected nothing
    bool aiming = false;                  // the next click on stage aims the selection there
    bool instant_moves = false;           // pan and tilt jump instead of moving at the fixtures' speeds
    std::vector<gl::Texture> thumbnails;  // per show gobo
};

void prepare_fixture_panel(FixturePanelState& state, const Show& show);
// Inside a window the caller opened.
void fixture_panel(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state);

// A click in the viewport along `ray`: aims the selection at the stage point it meets when
// aiming, else selects the fixture it meets (adding to the selection with `add`). Returns
// whether it used the click.
bool fixture_click(const Show& show, Stage& stage, Stage::Time now, FixturePanelState& state, const Ray& ray, bool add);

// Selects exactly the fixtures numbered in `numbers` ("101-104, 201"); how many, or why not
// (previs::select_numbered), changing nothing then.
Result<std::size_t> select_fixtures(const Show& show, FixturePanelState& state, std::string_view numbers);

}  // namespace previs::app
