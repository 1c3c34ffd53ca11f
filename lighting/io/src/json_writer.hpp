// Writing JSON as previs's files are written (cue files, show files): numbers by the shortest text
// that reads back the same, objects on one line with a space after each colon and comma, the way
// people write them by hand, so that saved files diff well and load -> save -> load is exact.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace previs::io {

using Ordered = nlohmann::ordered_json;

// A double as JSON: whole numbers without ".0", so that "fade": 3 stays 3.
Ordered number(double v);
// A float by the shortest decimal that reads back as the same float: 0.2f is written 0.2, not
// 0.20000000298023224.
Ordered number(float v);
Ordered vec3_json(glm::vec3 v);  // [x, y, z], each as number(float)

// One line of JSON with a space after each colon and comma.
std::string compact(const Ordered& j);

}  // namespace previs::io
