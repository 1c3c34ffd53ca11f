// The physical state of one fixture, as the renderer consumes it: what its DMX decodes to, or
// what the UI and cues set directly. Angles in degrees, levels 0..1.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace previs {

struct GoboState {
    int slot = 0;               // index into the type's gobo wheel; 0 = open
    float rotation_deg = 0.0f;  // indexed rotation
    float spin_rpm = 0.0f;      // continuous rotation added to rotation_deg over time
    float shake_hz = 0.0f;      // 0 = no shake

    bool operator==(const GoboState&) const = default;
};

enum class ShutterMode { open, closed, strobe };

// The bounds cue files and the command line put on a state's turning and repeating numbers.
inline constexpr float kMaxRotationDeg = 720.0f;  // an indexed rotation: two turns either way
inline constexpr float kMaxSpinRpm = 1000.0f;
inline constexpr float kMaxRateHz = 100.0f;  // a strobe or a shake

// What a cell's own channels set (FixtureType::cells, DmxChannel::cell): its level, multiplied by
// the fixture's dimmer, and its colour, multiplied by the fixture's.
struct CellState {
    float dimmer = 1.0f;
    glm::vec3 color{1.0f};

    bool operator==(const CellState&) const = default;
};

struct FixtureState {
    float pan_deg = 0.0f;
    float tilt_deg = 0.0f;
    float zoom_deg = 25.0f;  // beam angle
    float dimmer = 0.0f;     // after the type's dimmer curve
    glm::vec3 color{1.0f};   // linear filter: colour wheel x CMY x CTO x RGB
    int color_slot = 0;
    std::array<GoboState, 2> gobos{};
    int prism_slot = 0;  // index into the type's prism wheel; 0 = no prism
    float prism_rotation_deg = 0.0f;
    float prism_spin_rpm = 0.0f;
    float focus = 0.5f;  // 0 near .. 1 far; 0.5 = sharp at the throw distance
    float iris = 1.0f;   // 1 = fully open
    float frost = 0.0f;
    ShutterMode shutter = ShutterMode::open;
    float strobe_hz = 0.0f;
    float haze_output = 0.0f;  // a hazer's output, 0 = off .. 1 = full (frame_atmosphere)
    float fan = 0.0f;          // a hazer's fan, 0 = off .. 1 = full
    // One per type cell where the fixture's mode has per-cell channels (decode), or a cue or the
    // programmer set cells; empty: every cell follows the fixture alone (CellState's defaults).
    std::vector<CellState> cells{};

    bool operator==(const FixtureState&) const = default;
};

}  // namespace previs
