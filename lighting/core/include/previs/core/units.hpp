// Unit conversions. Files and the UI speak degrees; the math inside speaks radians.
#pragma once

namespace previs {

inline constexpr float kPi = 3.14159265358979323846f;

constexpr float radians(float degrees) { return degrees * (kPi / 180.0f); }
constexpr float degrees(float radians) { return radians * (180.0f / kPi); }

}  // namespace previs
