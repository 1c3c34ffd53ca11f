// The Modbus TCP server: one I/O thread owns the listening socket (made by libmodbus) and every
// connection; the renderer copies the universes with snapshot() under a short lock, never
// waiting on the network (as OLA's OpenDmxThread hands DMX over).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "previs/control/access.hpp"
#include "previs/control/protocol.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/result.hpp"

namespace previs::control {

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 1502;        // 0: an ephemeral port, see Server::port()
    int universes = 8;
    int max_clients = 64;   // more are accepted and closed at once
    std::vector<Ipv4Network> allow;  // not empty: peers outside all of them are closed at once
    std::function<std::chrono::steady_clock::time_point()> clock = std::chrono::steady_clock::now;
};

// Counters since the start; refusals by kind.
struct ServerStats {
    std::uint64_t requests = 0;  // frames answered, refusals included
    std::uint64_t refused_function = 0;
    std::uint64_t refused_address = 0;
    std::uint64_t refused_value = 0;
    std::uint64_t malformed = 0;  // connections closed for a malformed frame
    std::uint64_t not_allowed = 0;  // connections closed at once: the peer is outside `allow`
    std::uint64_t accepted = 0;   // connections accepted
    int clients = 0;              // connected now
    std::vector<std::string> peers;  // their addresses, "A.B.C.D:PORT"
    std::array<std::uint64_t, kCoilCount> presses{};
    std::uint64_t refused() const { return refused_function + refused_address + refused_value + malformed + not_allowed; }
};

class Server {
public:
    // Listens and starts the I/O thread. "HOST:PORT: address already in use" and the like.
    static Result<std::unique_ptr<Server>> start(ServerOptions options);
    ~Server();  // stops and joins the I/O thread
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    int port() const;             // the port actually bound
    std::string address() const;  // "HOST:PORT"
    std::vector<Universe> snapshot() const;
    ServerStats stats() const;
    // Coil presses since the last call, in the order they arrived.
    std::vector<Coil> take_presses();
    // What the status input registers report about the renderer.
    void report_frame(std::uint32_t frames_rendered, std::uint32_t last_frame_us);
    void report_snapshot(std::uint32_t number);

    struct Impl;

private:
    explicit Server(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// "HOST:PORT" -> host, port; the port 0..65535.
Result<std::pair<std::string, int>> parse_endpoint(const std::string& text);

// The server's options from their command-line spelling; the message names the option and the
// value: "--allow: \"10.0.0.0/33\" is not an IPv4 network (A.B.C.D/N)".
Result<ServerOptions> server_options(const std::string& listen, std::span<const std::string> allow,
                                     int universes);

}  // namespace previs::control
