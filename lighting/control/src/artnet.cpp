#include "previs/control/artnet.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace previs::control {

namespace {

constexpr std::array<std::uint8_t, 8> kId{'A', 'r', 't', '-', 'N', 'e', 't', 0};
constexpr std::uint16_t kOpPoll = 0x2000, kOpPollReply = 0x2100, kOpDmx = 0x5000, kOpSync = 0x5200;
constexpr std::size_t kPollSize = 14, kPollTargetedSize = 18, kSyncSize = 14;
// ESTA's prototype manufacturer id and Art-Net's "unknown" OEM code: previs has neither assigned.
constexpr std::uint16_t kEstaPrototype = 0x7FF0, kOemUnknown = 0x00FF;

std::string bytes_of(std::size_t got, std::size_t wanted) {
    return "(" + std::to_string(got) + " of " + std::to_string(wanted) + " bytes)";
}

// The packets' header: ID, OpCode (little endian) and, for those that carry it, ProtVer 14.
std::vector<std::uint8_t> header(std::uint16_t opcode, bool version = true) {
    std::vector<std::uint8_t> p(kId.begin(), kId.end());
    p.push_back(static_cast<std::uint8_t>(opcode & 0xFF));
    p.push_back(static_cast<std::uint8_t>(opcode >> 8));
    if (version) {
        p.push_back(0);
        p.push_back(kArtNetProtocolVersion);
    }
    return p;
}

void put_text(std::span<std::uint8_t> field, std::string_view text) {
    const std::size_t n = std::min(text.size(), field.size() - 1);  // always NUL-terminated
    std::memcpy(field.data(), text.data(), n);
}

}  // namespace

std::string port_address_text(PortAddress address) {
    return std::to_string(address.net) + ":" + std::to_string(address.sub) + ":" + std::to_string(address.universe);
}

Result<ArtPacket> parse_artnet(std::span<const std::uint8_t> d) {
    if (d.size() < 10 || !std::equal(kId.begin(), kId.end(), d.begin()))
        return fail("not Art-Net (no \"Art-Net\" header)");
    const std::uint16_t opcode = static_cast<std::uint16_t>(d[8] | d[9] << 8);
    switch (opcode) {
        case kOpDmx: {
            if (d.size() < kArtDmxHeader) return fail("ArtDmx: truncated " + bytes_of(d.size(), kArtDmxHeader));
            const std::size_t length = static_cast<std::size_t>(d[16] << 8 | d[17]);
            if (length < 2 || length > 512 || length % 2 != 0)
                return fail("ArtDmx: length " + std::to_string(length) + " is not 2..512 and even");
            if (d.size() < kArtDmxHeader + length)
                return fail("ArtDmx: truncated " + bytes_of(d.size(), kArtDmxHeader + length));
            ArtDmx dmx;
            dmx.sequence = d[12];
            dmx.physical = d[13];
            dmx.address = PortAddress::of(static_cast<std::uint16_t>((d[15] & 0x7F) << 8 | d[14]));
            dmx.data.assign(d.begin() + kArtDmxHeader, d.begin() + static_cast<std::ptrdiff_t>(kArtDmxHeader + length));
            return dmx;
        }
        case kOpPoll: {
            if (d.size() < kPollSize) return fail("ArtPoll: truncated " + bytes_of(d.size(), kPollSize));
            ArtPoll poll{d[12], std::nullopt};
            if ((poll.flags & kArtPollTargeted) && d.size() >= kPollTargetedSize)
                poll.target = PortAddressRange{.bottom = static_cast<std::uint16_t>(d[16] << 8 | d[17]),
                                               .top = static_cast<std::uint16_t>(d[14] << 8 | d[15])};
            return poll;
        }
        case kOpSync:
            if (d.size() < kSyncSize) return fail("ArtSync: truncated " + bytes_of(d.size(), kSyncSize));
            return ArtSync{};
        default: return ArtOther{opcode};
    }
}

std::vector<std::uint8_t> art_poll_reply(const PollReplyInfo& info) {
    assert(info.universes.size() <= 4 && info.receiving.size() == info.universes.size());
    std::vector<std::uint8_t> p = header(kOpPollReply, false);
    p.resize(kArtPollReplySize, 0);
    std::copy(info.ip.begin(), info.ip.end(), p.begin() + 10);
    p[14] = kArtNetPort & 0xFF;  // little endian, the one field that is
    p[15] = kArtNetPort >> 8;
    p[17] = 1;  // VersInfo: previs's own firmware revision
    p[18] = static_cast<std::uint8_t>(info.net);
    p[19] = static_cast<std::uint8_t>(info.sub);
    p[20] = kOemUnknown >> 8;
    p[21] = kOemUnknown & 0xFF;
    // Status1: indicators normal (11), Port-Addresses set by the node's own configuration (01).
    p[23] = 0xD0;
    p[24] = kEstaPrototype & 0xFF;
    p[25] = kEstaPrototype >> 8;
    put_text(std::span(p).subspan(26, 18), info.short_name);
    put_text(std::span(p).subspan(44, 64), info.long_name);
    put_text(std::span(p).subspan(108, 64), info.report);
    p[173] = static_cast<std::uint8_t>(info.universes.size());
    for (std::size_t i = 0; i < info.universes.size(); ++i) {
        p[174 + i] = 0x80;                                                // PortTypes: outputs DMX512 from Art-Net
        p[182 + i] = info.receiving[i] ? 0x80 : 0x00;                     // GoodOutputA: data being output
        p[190 + i] = static_cast<std::uint8_t>(info.universes[i] & 0xF);  // SwOut
    }
    p[200] = 0x00;                                               // Style: StNode
    std::copy(info.ip.begin(), info.ip.end(), p.begin() + 207);  // BindIp: this node's root address
    p[211] = info.bind_index;
    p[212] = 0x08;  // Status2: 15-bit Port-Addresses (Art-Net 3 and 4)
    return p;
}

std::vector<std::uint8_t> art_dmx(PortAddress address, std::uint8_t sequence, std::span<const std::uint8_t> slots) {
    assert(!slots.empty() && slots.size() <= 512);
    const std::size_t length = std::max<std::size_t>(2, (slots.size() + 1) & ~std::size_t{1});  // even, >= 2
    std::vector<std::uint8_t> p = header(kOpDmx);
    const std::uint16_t value = address.value();
    p.insert(p.end(), {sequence, 0, static_cast<std::uint8_t>(value & 0xFF), static_cast<std::uint8_t>(value >> 8),
                       static_cast<std::uint8_t>(length >> 8), static_cast<std::uint8_t>(length & 0xFF)});
    p.insert(p.end(), slots.begin(), slots.end());
    p.resize(kArtDmxHeader + length, 0);
    return p;
}

std::vector<std::uint8_t> art_poll() {
    std::vector<std::uint8_t> p = header(kOpPoll);
    p.insert(p.end(), {0x00, 0x00});  // Flags: reply only when polled; DiagPriority
    return p;
}

std::vector<std::uint8_t> art_sync() {
    std::vector<std::uint8_t> p = header(kOpSync);
    p.insert(p.end(), {0x00, 0x00});  // Aux1, Aux2
    return p;
}

}  // namespace previs::control
