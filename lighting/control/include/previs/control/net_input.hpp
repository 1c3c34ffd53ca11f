// Art-Net and sACN input: one I/O thread owns a UDP socket per protocol and feeds each datagram to
// a DmxReceiver; the renderer copies the universes with snapshot() under a short lock, as it does
// the Modbus server's (the network stays one source of the stage).
//
// Each socket is bound to the wildcard address, because broadcast (Art-Net) and multicast (sACN)
// datagrams arrive only there, and keeps only what arrives on the chosen interface (IP_PKTINFO):
// by default loopback, so nothing from another interface is applied or answered. sACN joins the
// multicast group of every configured universe on that interface (20 a socket, Linux's default
// limit, so more universes take more sockets on the one port), and takes unicast too.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "previs/control/dmx_receiver.hpp"
#include "previs/core/result.hpp"

namespace previs::control {

struct NetInputOptions {
    std::string interface = "127.0.0.1";  // the IPv4 address of the interface listened on
    UniverseMap map;                      // an empty side is not listened for
    int artnet_port = kArtNetPort;        // 0: an ephemeral port (the tests), see NetInput::artnet_port()
    int sacn_port = kSacnPort;
    // ArtPollReplies go to the poller's address on this port, whichever port it polled from
    // (Art-Net 4: unicast to the controller, on 6454 as every Art-Net packet); the tests' own socket.
    int artnet_reply_port = kArtNetPort;
    std::string name = "previs";  // ArtPollReply's short name
    std::function<std::chrono::steady_clock::time_point()> clock = std::chrono::steady_clock::now;
};

class NetInput {
public:
    // Binds, joins the groups and starts the I/O thread. "sACN 127.0.0.1:5568: address already in
    // use", "--dmx-interface: no interface has the address 10.9.9.9".
    static Result<std::unique_ptr<NetInput>> start(NetInputOptions options);
    ~NetInput();  // stops and joins the I/O thread
    NetInput(const NetInput&) = delete;
    NetInput& operator=(const NetInput&) = delete;

    int artnet_port() const;  // the ports bound; 0 where the protocol is off
    int sacn_port() const;
    // "Art-Net on 127.0.0.1:6454 (0:0:0=1), sACN on 127.0.0.1:5568 (1-4)"
    std::string description() const;
    std::vector<Universe> snapshot() const;  // universe u at index u - 1
    std::vector<SourceInfo> sources() const;
    ReceiverStats stats() const;
    std::uint64_t other_interface() const;  // datagrams dropped: they came in on another interface

    struct Impl;

private:
    explicit NetInput(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

// "1-4, 7" for the window and the description.
std::string universe_list_text(std::vector<int> universes);

}  // namespace previs::control
