// Art-Net 4 packets as previs receives and answers them: ArtDmx, ArtPoll and ArtSync parsed from
// one datagram, ArtPollReply built; the console side builds ArtDmx, ArtPoll and ArtSync. Pure
// functions of bytes, tested from literal packets (as OLA's ArtNetNodeTest is).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::control {

inline constexpr int kArtNetPort = 6454;
inline constexpr std::uint16_t kArtNetProtocolVersion = 14;
inline constexpr std::size_t kArtDmxHeader = 18;
inline constexpr std::size_t kArtPollReplySize = 239;

// A 15-bit Port-Address: net (0..127), sub-net (0..15), universe (0..15).
struct PortAddress {
    int net = 0, sub = 0, universe = 0;
    std::uint16_t value() const { return static_cast<std::uint16_t>(net << 8 | sub << 4 | universe); }
    static PortAddress of(std::uint16_t value) { return {value >> 8 & 0x7F, value >> 4 & 0xF, value & 0xF}; }
    bool operator==(const PortAddress&) const = default;
};
// "0:0:1"
std::string port_address_text(PortAddress address);

struct ArtDmx {
    std::uint8_t sequence = 0;  // 0: the sender does not number its packets
    std::uint8_t physical = 0;
    PortAddress address;
    std::vector<std::uint8_t> data;  // 2..512 slots, an even count
};
// An inclusive range of Port-Addresses, as a targeted ArtPoll names it.
struct PortAddressRange {
    std::uint16_t bottom = 0, top = 0;
    bool holds(PortAddress address) const { return address.value() >= bottom && address.value() <= top; }
    bool operator==(const PortAddressRange&) const = default;
};
inline constexpr std::uint8_t kArtPollTargeted = 0x20;  // Flags bit 5: Targeted Mode (Art-Net 4)
struct ArtPoll {
    std::uint8_t flags = 0;
    // Targeted Mode: only nodes with a Port-Address in the range answer. Set when Flags bit 5 is
    // and the packet holds TargetPortAddressTop and -Bottom (bytes 14-17, big endian); a shorter
    // (pre-Art-Net 4) ArtPoll has no target fields and is untargeted, whatever its flags say.
    std::optional<PortAddressRange> target;
};
struct ArtSync {};
// Another OpCode previs does not act on (ArtPollReply of another node, ArtAddress, RDM...).
struct ArtOther {
    std::uint16_t opcode = 0;
};
using ArtPacket = std::variant<ArtDmx, ArtPoll, ArtSync, ArtOther>;

// One datagram. The message names what is wrong: "not Art-Net (no \"Art-Net\" header)",
// "ArtDmx: truncated (20 of 530 bytes)", "ArtDmx: length 513 is not 2..512 and even".
Result<ArtPacket> parse_artnet(std::span<const std::uint8_t> datagram);

// What a node says of itself in its ArtPollReply: at most 4 output ports sharing net and sub-net
// (a node with more sends one reply per group, bind_index 1, 2, ...).
struct PollReplyInfo {
    std::array<std::uint8_t, 4> ip{};                                  // the address the reply is sent from
    std::string short_name = "previs";                                 // at most 17 characters are sent
    std::string long_name = "previs stage-lighting previsualisation";  // at most 63
    std::string report;                                                // NodeReport, at most 63
    int net = 0, sub = 0;
    std::vector<int> universes;   // the ports' universe nibbles, at most 4
    std::vector<bool> receiving;  // per port: data received lately (GoodOutputA bit 7)
    std::uint8_t bind_index = 1;
};
std::vector<std::uint8_t> art_poll_reply(const PollReplyInfo& info);

// For the console: the packets a controller sends.
std::vector<std::uint8_t> art_dmx(PortAddress address, std::uint8_t sequence, std::span<const std::uint8_t> slots);
std::vector<std::uint8_t> art_poll();
std::vector<std::uint8_t> art_sync();

}  // namespace previs::control
