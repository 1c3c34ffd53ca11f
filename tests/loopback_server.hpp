// A Modbus server on loopback for the network tests: `port` 0 takes an ephemeral one.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "previs/control/modbus_server.hpp"

namespace previs::control::test {

inline std::unique_ptr<Server> start_server(int port, int universes) {
    ServerOptions options;
    options.port = port;
    options.universes = universes;
    auto server = Server::start(options);
    if (!server) {
        ADD_FAILURE() << server.error().message;
        return nullptr;
    }
    return std::move(*server);
}

}  // namespace previs::control::test
