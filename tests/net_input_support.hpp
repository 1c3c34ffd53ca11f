// What the network input tests share: a NetInput on loopback, on ports the system picks.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <utility>

#include "previs/control/net_input.hpp"

namespace previs::control::test {

inline std::unique_ptr<NetInput> start_input(UniverseMap map) {
    NetInputOptions options;
    options.map = std::move(map);
    options.artnet_port = 0;
    options.sacn_port = 0;
    auto input = NetInput::start(options);
    if (!input) {
        ADD_FAILURE() << input.error().message;
        return nullptr;
    }
    return std::move(*input);
}

}  // namespace previs::control::test
