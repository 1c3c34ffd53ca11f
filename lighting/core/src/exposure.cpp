#include "previs/core/exposure.hpp"

#include <algorithm>
#include <vector>

namespace previs {

float ev100_from_luminance(float cd_m2) {
    constexpr float iso = 100.0f, k = 12.5f;
    return std::clamp(std::log2(std::max(cd_m2, kMeterFloor) * iso / k), kMinEv100, kMaxEv100);
}

std::optional<float> log_average_luminance(std::span<const float> cd_m2) {
    double sum = 0.0;
    std::size_t n = 0;
    for (const float l : cd_m2)
        if (l >= kMeterFloor) {
            sum += std::log2(double(l));
            ++n;
        }
    if (n == 0) return std::nullopt;
    return float(std::exp2(sum / double(n)));
}

std::optional<float> metered_luminance(std::span<const glm::vec4> samples, float house_lux) {
    std::vector<float> lit, all;
    for (const glm::vec4& s : samples) {
        all.push_back(luminance(glm::vec3(s)));
        if (s.w > 2.0f * house_lux) lit.push_back(all.back());
    }
    if (auto average = log_average_luminance(lit)) return average;
    return log_average_luminance(all);
}

float adapt_ev100(float current, float target, double dt_s, double time_constant_s) {
    const double share = 1.0 - std::exp(-std::max(dt_s, 0.0) / time_constant_s);
    return float(double(current) + (double(target) - double(current)) * share);
}

void AutoExposure::follow(std::span<const glm::vec4> samples, float house_lux, double dt_s) {
    if (!on || locked) return;
    if (const auto average = metered_luminance(samples, house_lux))
        ev100 = adapt_ev100(ev100, ev100_from_luminance(*average), dt_s, kAdaptTime_s);
}

}  // namespace previs
