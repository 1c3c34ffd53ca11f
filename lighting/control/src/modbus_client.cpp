#include "previs/control/modbus_client.hpp"

#include <cerrno>

namespace previs::control {

std::unexpected<Error> Client::error(const std::string& what) const {
    return fail(where_ + ": " + what + ": " + modbus_strerror(errno));
}

Result<Client> Client::connect(const std::string& host, int port, int timeout_ms) {
    const std::string where = host + ":" + std::to_string(port);
    std::unique_ptr<modbus_t, Free> ctx(modbus_new_tcp(host.c_str(), port));
    if (!ctx) return fail(where + ": " + modbus_strerror(errno));
    modbus_set_response_timeout(ctx.get(), static_cast<std::uint32_t>(timeout_ms / 1000),
                                static_cast<std::uint32_t>(timeout_ms % 1000) * 1000);
    if (modbus_connect(ctx.get()) != 0) return fail(where + ": connect: " + modbus_strerror(errno));
    return Client(std::move(ctx), where);
}

Result<void> Client::write_register(int address, std::uint16_t value) {
    if (modbus_write_register(ctx_.get(), address, value) != 1)
        return error("write register " + std::to_string(address));
    return {};
}

Result<void> Client::write_registers(int address, std::span<const std::uint16_t> values) {
    const int count = static_cast<int>(values.size());
    if (modbus_write_registers(ctx_.get(), address, count, values.data()) != count)
        return error("write " + std::to_string(count) + " registers at " + std::to_string(address));
    return {};
}

Result<std::vector<std::uint16_t>> Client::read_registers(int address, int count) {
    std::vector<std::uint16_t> values(static_cast<std::size_t>(count));
    if (modbus_read_registers(ctx_.get(), address, count, values.data()) != count)
        return error("read " + std::to_string(count) + " registers at " + std::to_string(address));
    return values;
}

Result<std::vector<std::uint16_t>> Client::read_input_registers(int address, int count) {
    std::vector<std::uint16_t> values(static_cast<std::size_t>(count));
    if (modbus_read_input_registers(ctx_.get(), address, count, values.data()) != count)
        return error("read " + std::to_string(count) + " input registers at " + std::to_string(address));
    return values;
}

Result<void> Client::press(Coil coil) {
    if (modbus_write_bit(ctx_.get(), static_cast<int>(coil), 1) != 1)
        return error("press coil " + std::to_string(static_cast<int>(coil)));
    return {};
}

}  // namespace previs::control
