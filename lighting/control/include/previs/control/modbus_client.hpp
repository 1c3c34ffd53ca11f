// A Modbus TCP client of previs's register map (for the console and the tests): libmodbus's
// modbus_t wrapped at the boundary, its -1/errno turned into Results with modbus_strerror.
#pragma once

#include <modbus.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "previs/control/modbus_protocol.hpp"
#include "previs/core/result.hpp"

namespace previs::control {

class Client {
public:
    // Connects, with a response timeout (the console waits no longer for a reply).
    static Result<Client> connect(const std::string& host, int port, int timeout_ms = 1000);

    Result<void> write_register(int address, std::uint16_t value);
    Result<void> write_registers(int address, std::span<const std::uint16_t> values);
    Result<std::vector<std::uint16_t>> read_registers(int address, int count);
    Result<std::vector<std::uint16_t>> read_input_registers(int address, int count);
    Result<void> press(Coil coil);

    // The holding register of universe u, slot s (both from 1).
    static int register_of(int universe, int slot) { return (universe - 1) * 512 + (slot - 1); }

private:
    struct Free {
        void operator()(modbus_t* ctx) const {
            modbus_close(ctx);
            modbus_free(ctx);
        }
    };
    explicit Client(std::unique_ptr<modbus_t, Free> ctx, std::string where)
        : ctx_(std::move(ctx)), where_(std::move(where)) {}
    std::unique_ptr<modbus_t, Free> ctx_;
    std::string where_;  // "HOST:PORT", the start of every message
    std::unexpected<Error> error(const std::string& what) const;
};

}  // namespace previs::control
