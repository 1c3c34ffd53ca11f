// sACN (ANSI E1.31) data packets: the root, framing and DMP layers of one datagram checked and
// parsed, and built for the console side. Pure functions of bytes, tested from literal packets.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::control {

inline constexpr int kSacnPort = 5568;
inline constexpr int kSacnMaxUniverse = 63999;
inline constexpr int kSacnMaxPriority = 200;
inline constexpr int kSacnDefaultPriority = 100;
inline constexpr std::size_t kSacnHeader = 126;  // root + framing + DMP up to the first slot

using Cid = std::array<std::uint8_t, 16>;

struct SacnData {
    Cid cid{};
    std::string source_name;
    int priority = kSacnDefaultPriority;  // 0..200
    std::uint8_t sequence = 0;
    bool preview = false;     // visualisation data, not for the stage
    bool terminated = false;  // the source stops sending this universe
    int universe = 1;         // 1..63999
    std::uint8_t start_code = 0;
    std::vector<std::uint8_t> slots;  // 0..512, after the start code
};

// One datagram. The message names the layer and the field: "root layer: vector 0x00000009 is not
// E1.31 data (0x00000004)", "framing layer: priority 201 is not 0..200", "DMP layer: truncated
// (100 of at least 126 bytes)". A universe-discovery or synchronisation packet (the root's extended
// vector) is not data: "root layer: extended packet (discovery or sync), not data".
Result<SacnData> parse_sacn(std::span<const std::uint8_t> datagram);

// A synchronisation or universe-discovery packet (the root layer's extended vector): well formed
// E1.31 that carries no DMX, ignored rather than refused.
bool is_sacn_extended(std::span<const std::uint8_t> datagram);

// The multicast group of a universe: 239.255.hi.lo, host byte order.
std::uint32_t sacn_multicast_group(int universe);

// For the console: one data packet.
std::vector<std::uint8_t> sacn_packet(const SacnData& data);

// "e4b1...": a CID as 32 hex digits.
std::string cid_text(const Cid& cid);

}  // namespace previs::control
