#include "previs/core/text.hpp"
#include "previs/control/modbus_access.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>

namespace previs::control {

bool Ipv4Network::contains(std::uint32_t peer) const {
    const std::uint32_t mask = prefix == 0 ? 0u : ~std::uint32_t{0} << (32 - prefix);
    return (peer & mask) == (address & mask);
}

Result<std::uint32_t> parse_ipv4_address(const std::string& text) {
    in_addr addr{};
    if (::inet_pton(AF_INET, text.c_str(), &addr) != 1) return fail(in_quotes(text) + " is not an IPv4 address");
    return ntohl(addr.s_addr);
}

Result<Ipv4Network> parse_ipv4_network(const std::string& text) {
    const auto bad = [&] { return fail(in_quotes(text) + " is not an IPv4 network (A.B.C.D/N)"); };
    const auto slash = text.find('/');
    if (slash == std::string::npos) return bad();
    const std::string digits = text.substr(slash + 1);
    if (digits.empty() || digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos)
        return bad();
    const int prefix = std::stoi(digits);
    if (prefix > 32) return bad();
    const auto address = parse_ipv4_address(text.substr(0, slash));
    if (!address) return bad();
    Ipv4Network network{.address = *address, .prefix = prefix};
    network.address &= prefix == 0 ? 0u : ~std::uint32_t{0} << (32 - prefix);
    return network;
}

bool peer_allowed(std::span<const Ipv4Network> allow, std::uint32_t peer) {
    return allow.empty() ||
           std::any_of(allow.begin(), allow.end(), [peer](const Ipv4Network& n) { return n.contains(peer); });
}

}  // namespace previs::control
