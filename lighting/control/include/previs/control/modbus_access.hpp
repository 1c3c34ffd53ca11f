// Which peers may connect: IPv4 networks in CIDR notation, parsed and matched as plain functions.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "previs/core/result.hpp"

namespace previs::control {

// An IPv4 network; addresses in host byte order. The bits past the prefix are cleared.
struct Ipv4Network {
    std::uint32_t address = 0;
    int prefix = 0;  // 0..32
    bool contains(std::uint32_t peer) const;
    bool operator==(const Ipv4Network&) const = default;
};

// "A.B.C.D/N" (N 0..32). The message names the value:
// "\"10.0.0.0/33\" is not an IPv4 network (A.B.C.D/N)"; the caller prefixes the option.
Result<Ipv4Network> parse_ipv4_network(const std::string& text);

// No networks: every peer is allowed. Otherwise the peer must be in one of them.
bool peer_allowed(std::span<const Ipv4Network> allow, std::uint32_t peer);

// "127.0.0.1" -> 0x7F000001; only dotted quads.
Result<std::uint32_t> parse_ipv4_address(const std::string& text);

}  // namespace previs::control
