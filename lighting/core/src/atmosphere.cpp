#include "previs/core/atmosphere.hpp"

#include "previs/core/show.hpp"

namespace previs {

Atmosphere frame_atmosphere(const Show& show, std::span<const FixtureState>) {
    return show.atmosphere;
}

}  // namespace previs
