#include "previs/core/still_samples.hpp"

namespace previs {

int still_samples(ViewQuality quality, bool settled, const StillSampling& sampling) {
    if (quality == ViewQuality::fast || !settled) return 1;
    return sampling.samples;
}

bool add_still_sample(int held, int wanted, std::optional<RenderScale::Time> last_input, RenderScale::Time now,
                      const StillSampling& sampling) {
    if (held >= wanted) return false;
    return !last_input || now - *last_input >= sampling.input_rest;
}

}  // namespace previs
