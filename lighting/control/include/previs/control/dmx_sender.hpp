// The simulated console over Art-Net or sACN: the same streams as the Modbus sender (a chase, a
// cue list played console-side) at 44 Hz on the same steady schedule, sent as whole universes,
// the way a lighting console sends them. UDP has no answers: nothing is refused or reconnected.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>

#include "previs/control/dmx_receiver.hpp"
#include "previs/control/modbus_sender.hpp"
#include "previs/core/result.hpp"

namespace previs::control {

struct DmxDestination {
    Protocol protocol = Protocol::sacn;
    // Empty: sACN to each universe's multicast group, Art-Net to 127.0.0.1. Else unicast.
    std::string host;
    int port = 0;                         // 0: the protocol's (6454, 5568)
    std::string interface = "127.0.0.1";  // where multicast goes out
    std::string source;                   // the IPv4 address sent from; empty: the system's choice
    int priority = kSacnDefaultPriority;  // sACN's per-packet priority
    std::string source_name = "previs console";
};

// Previs universe U goes out as Art-Net port-address U - 1 (universe 1 is 0:0:0, as most consoles
// number them) and as E1.31 universe U.
PortAddress artnet_address_of(int universe);

// The slots of every universe the looks touch: each fixture patched there at `base` (the show's
// look, rig order), the chosen `fixtures` at their `looks` (as chase_looks gives them), so a
// whole universe sent changes only the chosen fixtures. Slots no fixture uses are 0.
std::map<int, std::array<std::uint8_t, kSlotsPerUniverse>> universe_frames(const Rig& rig,
                                                                           std::span<const FixtureState> base,
                                                                           std::span<const std::size_t> fixtures,
                                                                           std::span<const ChaseLook> looks);

struct DmxSenderStats {
    std::uint64_t frames = 0;
    std::uint64_t packets = 0;
    std::uint64_t failed = 0;  // sendto() refused a packet (no route, buffer full)
};

class DmxSender {
public:
    // `rig` and `base` (the show's patch and look) outlive the sender. The extras' writes are laid
    // over the universes the looks give; a universe only they name holds only them.
    DmxSender(const Rig& rig, std::span<const FixtureState> base, SenderStream stream, DmxDestination destination,
              StreamExtras extras = {});

    // "chase figure8: 4 fixtures (101-104) in universe 1 at 44 Hz over sACN to 239.255.0.1:5568 (multicast on
    // 127.0.0.1)"
    std::string header() const;
    // Frame n at start + n / 44 s, frames more than one behind skipped; until the stream's
    // duration or `stopped()`. sACN ends each universe's stream with stream-terminated packets,
    // so that previs drops the source at once rather than after 2.5 s. The start is now, or `start`.
    Result<DmxSenderStats> run(const SenderClock& clock, const std::function<bool()>& stopped,
                               std::optional<SenderClock::Clock::time_point> start = {}) const;
    // "chase figure8 stopped: 44 frames, 44 packets over sACN, 0 failed"
    std::string summary(const DmxSenderStats& stats) const;

private:
    const Rig& rig_;
    std::span<const FixtureState> base_;
    SenderStream stream_;
    DmxDestination destination_;
    StreamExtras extras_;
};

}  // namespace previs::control
