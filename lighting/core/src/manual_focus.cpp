#include "previs/core/manual_focus.hpp"

#include <cassert>
#include <charconv>
#include <string>
#include <tuple>

#include "previs/core/param.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

// Degrees as typed: the shortest text that reads back as the same float.
std::string degrees(float v) {
    if (v == 0.0f) return "0";  // -0 too
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    return std::string(text, end);
}

std::string fixture_text(const Fixture& f) { return "fixture " + std::to_string(f.number) + " " + in_quotes(f.name); }

}  // namespace

bool focused_by_hand(const FixtureType& type, const DmxMode& mode) {
    const ParamSet driven = mode_params(mode);
    return (type.pan_range_deg > 0.0f && !driven.test(std::size_t(Param::Pan))) ||
           (type.tilt_range_deg > 0.0f && !driven.test(std::size_t(Param::Tilt)));
}

Result<std::vector<FixtureState>> plan_focus(const Show& show, std::span<const std::size_t> selection,
                                             const ManualFocus& focus) {
    std::vector<FixtureState> looks = show.fixture_states;
    for (const std::size_t i : selection) {
        assert(i < show.rig.fixtures.size());
        const Fixture& fixture = show.rig.fixtures[i];
        const FixtureType& type = show.rig.types[fixture.type];
        const DmxMode* mode = type.find_mode(fixture.mode);
        assert(mode);
        if (!focused_by_hand(type, *mode))
            return fail("focus: " + fixture_text(fixture) + " is not focused by hand (its DMX mode " +
                        in_quotes(mode->name) + " drives its pan and tilt)");
        const ParamSet driven = mode_params(*mode);
        for (const auto& [value, param, range, field] :
             {std::tuple{focus.pan_deg, Param::Pan, type.pan_range_deg, &FixtureState::pan_deg},
              std::tuple{focus.tilt_deg, Param::Tilt, type.tilt_range_deg, &FixtureState::tilt_deg}}) {
            if (!value) continue;
            const char* name = param == Param::Pan ? "pan" : "tilt";
            if (driven.test(std::size_t(param)))
                return fail("focus " + std::string(name) + ": " + fixture_text(fixture) + "'s DMX mode " +
                            in_quotes(mode->name) + " drives its " + name);
            const float half = 0.5f * range;
            if (!(*value >= -half && *value <= half))
                return fail("focus " + std::string(name) + ": " + degrees(*value) + " is out of " +
                            fixture_text(fixture) + "'s travel [" + degrees(-half) + ", " + degrees(half) + "]");
            looks[i].*field = *value;
        }
    }
    return looks;
}

}  // namespace previs
