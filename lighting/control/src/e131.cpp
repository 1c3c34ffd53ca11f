#include "previs/control/e131.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>

namespace previs::control {

namespace {

constexpr std::array<std::uint8_t, 12> kAcnId{'A', 'S', 'C', '-', 'E', '1', '.', '1', '7', 0, 0, 0};
constexpr std::uint32_t kVectorRootData = 0x00000004, kVectorRootExtended = 0x00000008;
constexpr std::uint32_t kVectorFramingData = 0x00000002;
constexpr std::uint8_t kVectorDmpSetProperty = 0x02, kDmpAddressType = 0xA1;
constexpr std::uint8_t kOptionPreview = 0x80, kOptionTerminated = 0x40;
constexpr std::size_t kRootStart = 16, kFramingStart = 38, kDmpStart = 115;

std::uint16_t u16(std::span<const std::uint8_t> d, std::size_t at) {
    return static_cast<std::uint16_t>(d[at] << 8 | d[at + 1]);
}
std::uint32_t u32(std::span<const std::uint8_t> d, std::size_t at) {
    return static_cast<std::uint32_t>(d[at]) << 24 | static_cast<std::uint32_t>(d[at + 1]) << 16 |
           static_cast<std::uint32_t>(d[at + 2]) << 8 | d[at + 3];
}
std::string hex(std::uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", value);
    return text;
}
void put16(std::vector<std::uint8_t>& p, std::size_t at, std::size_t value) {
    p[at] = static_cast<std::uint8_t>(value >> 8 & 0xFF);
    p[at + 1] = static_cast<std::uint8_t>(value & 0xFF);
}
void put32(std::vector<std::uint8_t>& p, std::size_t at, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) p[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
}

// A PDU's flags and length: the flags must be 0x7 and the length must reach exactly to the
// datagram's end (each of the three layers holds the rest of the packet).
Result<void> check_pdu(std::span<const std::uint8_t> d, std::size_t at, const char* layer) {
    const std::uint16_t field = u16(d, at);
    if ((field >> 12) != 0x7)
        return fail(std::string(layer) + ": flags 0x" + std::to_string(field >> 12) + " are not 0x7");
    const std::size_t length = field & 0x0FFF;
    if (length != d.size() - at)
        return fail(std::string(layer) + ": length " + std::to_string(length) + " disagrees with the packet's " +
                    std::to_string(d.size() - at) + " bytes");
    return {};
}

}  // namespace

Result<SacnData> parse_sacn(std::span<const std::uint8_t> d) {
    if (d.size() < kFramingStart)
        return fail("root layer: truncated (" + std::to_string(d.size()) + " of " + std::to_string(kFramingStart) +
                    " bytes)");
    if (u16(d, 0) != 0x0010 || u16(d, 2) != 0x0000 || !std::equal(kAcnId.begin(), kAcnId.end(), d.begin() + 4))
        return fail("root layer: not ACN (no \"ASC-E1.17\" preamble)");
    if (auto ok = check_pdu(d, kRootStart, "root layer"); !ok) return std::unexpected(ok.error());
    const std::uint32_t root_vector = u32(d, 18);
    if (root_vector == kVectorRootExtended) return fail("root layer: extended packet (discovery or sync), not data");
    if (root_vector != kVectorRootData)
        return fail("root layer: vector " + hex(root_vector) + " is not E1.31 data (" + hex(kVectorRootData) + ")");
    if (d.size() < kSacnHeader)
        return fail("DMP layer: truncated (" + std::to_string(d.size()) + " of at least " +
                    std::to_string(kSacnHeader) + " bytes)");
    if (auto ok = check_pdu(d, kFramingStart, "framing layer"); !ok) return std::unexpected(ok.error());
    if (const std::uint32_t v = u32(d, 40); v != kVectorFramingData)
        return fail("framing layer: vector " + hex(v) + " is not data (" + hex(kVectorFramingData) + ")");
    SacnData data;
    std::copy(d.begin() + 22, d.begin() + 38, data.cid.begin());
    const auto name = d.subspan(44, 64);
    data.source_name.assign(name.begin(), std::find(name.begin(), name.end(), 0));
    data.priority = d[108];
    if (data.priority > kSacnMaxPriority)
        return fail("framing layer: priority " + std::to_string(data.priority) + " is not 0..200");
    data.sequence = d[111];
    data.preview = d[112] & kOptionPreview;
    data.terminated = d[112] & kOptionTerminated;
    data.universe = u16(d, 113);
    if (data.universe < 1 || data.universe > kSacnMaxUniverse)
        return fail("framing layer: universe " + std::to_string(data.universe) + " is not 1..63999");
    if (auto ok = check_pdu(d, kDmpStart, "DMP layer"); !ok) return std::unexpected(ok.error());
    if (d[117] != kVectorDmpSetProperty || d[118] != kDmpAddressType || u16(d, 119) != 0 || u16(d, 121) != 1)
        return fail("DMP layer: not a set-property message from address 0 in steps of 1");
    const std::size_t count = u16(d, 123);
    if (count < 1 || count > 513 || count != d.size() - 125)
        return fail("DMP layer: property count " + std::to_string(count) + " disagrees with the packet's " +
                    std::to_string(d.size() - 125) + " values (1..513)");
    data.start_code = d[125];
    data.slots.assign(d.begin() + kSacnHeader, d.end());
    return data;
}

bool is_sacn_extended(std::span<const std::uint8_t> d) {
    return d.size() >= 22 && std::equal(kAcnId.begin(), kAcnId.end(), d.begin() + 4) &&
           u32(d, 18) == kVectorRootExtended;
}

std::uint32_t sacn_multicast_group(int universe) {
    assert(universe >= 1 && universe <= kSacnMaxUniverse);
    return 0xEFFF0000u | static_cast<std::uint32_t>(universe);
}

std::vector<std::uint8_t> sacn_packet(const SacnData& data) {
    assert(data.slots.size() <= 512);
    std::vector<std::uint8_t> p(kSacnHeader + data.slots.size(), 0);
    put16(p, 0, 0x0010);
    std::copy(kAcnId.begin(), kAcnId.end(), p.begin() + 4);
    put16(p, kRootStart, 0x7000 | (p.size() - kRootStart));
    put32(p, 18, kVectorRootData);
    std::copy(data.cid.begin(), data.cid.end(), p.begin() + 22);
    put16(p, kFramingStart, 0x7000 | (p.size() - kFramingStart));
    put32(p, 40, kVectorFramingData);
    std::copy_n(data.source_name.begin(), std::min<std::size_t>(data.source_name.size(), 63), p.begin() + 44);
    p[108] = static_cast<std::uint8_t>(data.priority);
    p[111] = data.sequence;
    p[112] = static_cast<std::uint8_t>((data.preview ? kOptionPreview : 0) | (data.terminated ? kOptionTerminated : 0));
    put16(p, 113, static_cast<std::size_t>(data.universe));
    put16(p, kDmpStart, 0x7000 | (p.size() - kDmpStart));
    p[117] = kVectorDmpSetProperty;
    p[118] = kDmpAddressType;
    put16(p, 121, 1);
    put16(p, 123, data.slots.size() + 1);
    p[125] = data.start_code;
    std::copy(data.slots.begin(), data.slots.end(), p.begin() + kSacnHeader);
    return p;
}

std::string cid_text(const Cid& cid) {
    std::string text;
    for (const std::uint8_t b : cid) {
        char two[3];
        std::snprintf(two, sizeof two, "%02x", b);
        text += two;
    }
    return text;
}

}  // namespace previs::control
