// Cameras saved with the show ("save camera NAME", the window's camera presets): named views kept
// in the show file beside the venue's cameras (Show::saved_cameras). One name is one camera across
// both lists, since --camera, the stills' file names and the presets choose cameras by name.
#pragma once

#include <string>
#include <string_view>

#include "previs/core/camera.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"

namespace previs {

// `camera` kept in show.saved_cameras: in place of the saved camera of its name, else after them.
// Refused as one line, changing nothing, when the name is empty or longer than kMaxNameBytes, or
// names a venue camera (the venue file's cameras are not the show's to change).
Result<void> save_camera(Show& show, Camera camera);
// The saved camera `name` gone; refused when there is none of that name (a venue camera too).
Result<void> delete_saved_camera(Show& show, std::string_view name);

}  // namespace previs
