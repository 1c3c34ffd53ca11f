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

#include "previs/control/modbus_access.hpp"
#include "previs/control/modbus_protocol.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/result.hpp"

namespace previs::control {

// A newcomer to a full table takes the place of the longest-idle peer when that one has sent no
// request for this long; else the newcomer is closed (a console at 44 Hz is never idle this long,
// so a table of live consoles is never broken into, and idle peers cannot lock one out).
inline constexpr std::chrono::steady_clock::duration kEvictableIdle = std::chrono::seconds(1);
// Out of file descriptors with none spare to shed the connection with: the listener rests this
// long instead of being polled (and failing) in a spin.
inline constexpr std::chrono::steady_clock::duration kAcceptBackoff = std::chrono::milliseconds(100);

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 1502;  // 0: an ephemeral port, see Server::port()
    int universes = 8;
    int max_clients = 64;  // a full table makes room as kEvictableIdle says
    // A peer that sends no complete request for this long is closed: a dead or silent peer does
    // not keep its place for ever. 0 < idle_timeout <= 24 h.
    std::chrono::steady_clock::duration idle_timeout = std::chrono::seconds(30);
    std::vector<Ipv4Network> allow;  // not empty: peers outside all of them are closed at once
    // The server's time: the universes' stamps, idleness, the accept back-off.
    std::function<std::chrono::steady_clock::time_point()> clock = std::chrono::steady_clock::now;
};

// Counters since the start; refusals by kind.
struct ServerStats {
    std::uint64_t requests = 0;  // frames answered, refusals included
    std::uint64_t refused_function = 0;
    std::uint64_t refused_address = 0;
    std::uint64_t refused_value = 0;
    std::uint64_t malformed = 0;        // connections closed for a malformed frame
    std::uint64_t not_allowed = 0;      // connections closed at once: the peer is outside `allow`
    std::uint64_t full = 0;             // connections closed at once: the table full, no peer idle kEvictableIdle
    std::uint64_t shed = 0;             // connections closed at once: out of file descriptors
    std::uint64_t accept_backoffs = 0;  // out of descriptors, none spare: the listener rested kAcceptBackoff
    std::uint64_t idle_closed = 0;      // peers closed after idle_timeout without a request
    std::uint64_t evicted = 0;          // longest-idle peers closed to make room for a newcomer
    std::uint64_t accepted = 0;         // connections accepted
    int clients = 0;                    // connected now
    std::vector<std::string> peers;     // their addresses, "A.B.C.D:PORT"
    std::array<std::uint64_t, kCoilCount> presses{};  // every press, coalesced ones included
    std::uint64_t snapshots_coalesced = 0;            // SNAPSHOT presses while one was pending
    std::uint64_t refused() const {
        return refused_function + refused_address + refused_value + malformed + not_allowed + full + shed;
    }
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
    std::chrono::steady_clock::duration idle_timeout() const;
    std::vector<Universe> snapshot() const;
    ServerStats stats() const;
    // Coil presses since the last call, in the order they arrived. A SNAPSHOT press while one is
    // pending here is coalesced into it (counted, not queued): taken in the same frame, it would
    // show the same picture, and a flood of presses cannot queue a flood of renders.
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
// value: "--allow: \"10.0.0.0/33\" is not an IPv4 network (A.B.C.D/N)", "--idle-timeout: nan is
// not 1..3600 (seconds)".
Result<ServerOptions> server_options(const std::string& listen, std::span<const std::string> allow, int universes,
                                     double idle_timeout_s = 30.0);

}  // namespace previs::control
