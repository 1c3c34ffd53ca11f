#include "previs/control/modbus_protocol.hpp"

#include <algorithm>

namespace previs::control {

std::vector<PlaybackPress> playback_presses(std::span<const Coil> coils) {
    std::vector<PlaybackPress> presses;
    for (const Coil c : coils) {
        if (c == Coil::go) presses.push_back(PlaybackPress::go);
        if (c == Coil::back) presses.push_back(PlaybackPress::back);
        if (c == Coil::release) presses.push_back(PlaybackPress::release);
    }
    return presses;
}

namespace {

std::uint16_t be16(std::span<const std::uint8_t> b, std::size_t at) {
    return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]);
}

void put16(std::vector<std::uint8_t>& out, std::uint32_t v) {
    const auto clamped = static_cast<std::uint16_t>(std::min<std::uint32_t>(v, 0xFFFF));
    out.push_back(static_cast<std::uint8_t>(clamped >> 8));
    out.push_back(static_cast<std::uint8_t>(clamped & 0xFF));
}

// The reply frame around `pdu`: the request's transaction and unit id, protocol 0.
std::vector<std::uint8_t> frame_reply(std::span<const std::uint8_t> request, const std::vector<std::uint8_t>& pdu) {
    std::vector<std::uint8_t> out{request[0], request[1], 0, 0};
    put16(out, pdu.size() + 1);
    out.push_back(request[6]);
    out.insert(out.end(), pdu.begin(), pdu.end());
    return out;
}

struct Map {
    std::span<Universe> universes;
    std::size_t registers() const { return universes.size() * kSlotsPerUniverse; }
    std::uint16_t read(std::size_t reg) const {
        return universes[reg / kSlotsPerUniverse].slots[reg % kSlotsPerUniverse];
    }
};

}  // namespace

FrameScan scan_frame(std::span<const std::uint8_t> stream) {
    if (stream.size() >= 4 && be16(stream, 2) != 0) return {FrameScan::malformed, 0};
    if (stream.size() < 6) return {FrameScan::incomplete, 0};
    const std::size_t length = be16(stream, 4);
    if (length < 2 || length > kMaxAduSize - 6) return {FrameScan::malformed, 0};
    if (stream.size() < 6 + length) return {FrameScan::incomplete, 0};
    return {FrameScan::complete, 6 + length};
}

Handled handle(std::span<const std::uint8_t> frame, std::span<Universe> universes, const Status& status,
               std::chrono::steady_clock::time_point now) {
    Handled h;
    const FrameScan scan = scan_frame(frame);
    if (scan.kind != FrameScan::complete || scan.size != frame.size()) {
        h.malformed = true;
        return h;
    }
    const std::span<const std::uint8_t> pdu = frame.subspan(kMbapSize);
    const std::uint8_t function = pdu[0];
    const Map map{universes};

    std::vector<std::uint8_t> out;
    auto refuse = [&](Exception e) {
        h.exception = e;
        h.reply = frame_reply(frame, {static_cast<std::uint8_t>(function | 0x80), static_cast<std::uint8_t>(e)});
        return h;
    };
    auto reply = [&](std::vector<std::uint8_t> body) {
        h.reply = frame_reply(frame, body);
        return h;
    };
    auto lies = [&] {  // the length field disagrees with what the function code says
        h.malformed = true;
        return h;
    };
    // Registers [first, first + count) read back as function, byte count, values.
    auto read_block = [&](std::size_t first, std::size_t count, auto&& value) {
        std::vector<std::uint8_t> body{function, static_cast<std::uint8_t>(count * 2)};
        for (std::size_t i = 0; i < count; ++i) put16(body, value(first + i));
        return body;
    };
    auto write_block = [&](std::size_t first, std::span<const std::uint8_t> values) {
        for (std::size_t i = 0; i < values.size() / 2; ++i) {
            const std::size_t reg = first + i;
            Universe& u = universes[reg / kSlotsPerUniverse];
            u.slots[reg % kSlotsPerUniverse] = static_cast<std::uint8_t>(be16(values, i * 2));
            u.updated = now;
        }
        h.wrote = true;
    };
    auto values_ok = [&](std::span<const std::uint8_t> values) {
        for (std::size_t i = 0; i + 1 < values.size(); i += 2)
            if (be16(values, i) > 255) return false;
        return true;
    };

    switch (function) {
        case 3:    // read holding registers
        case 4: {  // read input registers
            if (pdu.size() != 5) return lies();
            const std::size_t first = be16(pdu, 1), count = be16(pdu, 3);
            if (count < 1 || count > 125) return refuse(Exception::illegal_value);
            if (function == 3) {
                if (first + count > map.registers()) return refuse(Exception::illegal_address);
                return reply(read_block(first, count, [&](std::size_t r) { return map.read(r); }));
            }
            if (first + count > kStatusRegisters) return refuse(Exception::illegal_address);
            const std::array<std::uint32_t, kStatusRegisters> regs{
                status.frames_rendered, status.last_frame_us,      status.clients, status.requests, status.refused,
                status.last_snapshot,   status.snapshots_coalesced};
            return reply(read_block(first, count, [&](std::size_t r) { return regs[r]; }));
        }
        case 5: {  // write single coil
            if (pdu.size() != 5) return lies();
            const std::size_t coil = be16(pdu, 1);
            const std::uint16_t value = be16(pdu, 3);
            if (value != 0xFF00 && value != 0x0000) return refuse(Exception::illegal_value);
            if (coil >= kCoilCount) return refuse(Exception::illegal_address);
            if (value == 0xFF00) ++h.presses[coil];
            return reply({pdu.begin(), pdu.end()});
        }
        case 6: {  // write single register
            if (pdu.size() != 5) return lies();
            const std::size_t reg = be16(pdu, 1);
            if (reg >= map.registers()) return refuse(Exception::illegal_address);
            if (!values_ok(pdu.subspan(3, 2))) return refuse(Exception::illegal_value);
            write_block(reg, pdu.subspan(3, 2));
            return reply({pdu.begin(), pdu.end()});
        }
        case 15: {  // write multiple coils
            if (pdu.size() < 6 || pdu.size() != 6 + std::size_t{pdu[5]}) return lies();
            const std::size_t first = be16(pdu, 1), count = be16(pdu, 3);
            if (count < 1 || count > 0x7B0 || pdu[5] != (count + 7) / 8) return refuse(Exception::illegal_value);
            if (first + count > kCoilCount) return refuse(Exception::illegal_address);
            for (std::size_t i = 0; i < count; ++i)
                if (pdu[6 + i / 8] >> (i % 8) & 1) ++h.presses[first + i];
            return reply({pdu.begin(), pdu.begin() + 5});
        }
        case 16: {  // write multiple registers
            if (pdu.size() < 6 || pdu.size() != 6 + std::size_t{pdu[5]}) return lies();
            const std::size_t first = be16(pdu, 1), count = be16(pdu, 3);
            if (count < 1 || count > 123 || pdu[5] != count * 2) return refuse(Exception::illegal_value);
            if (first + count > map.registers()) return refuse(Exception::illegal_address);
            const auto values = pdu.subspan(6);
            if (!values_ok(values)) return refuse(Exception::illegal_value);
            write_block(first, values);
            return reply({pdu.begin(), pdu.begin() + 5});
        }
        case 23: {  // read/write multiple registers: the write happens first
            if (pdu.size() < 10 || pdu.size() != 10 + std::size_t{pdu[9]}) return lies();
            const std::size_t read_first = be16(pdu, 1), read_count = be16(pdu, 3);
            const std::size_t write_first = be16(pdu, 5), write_count = be16(pdu, 7);
            if (read_count < 1 || read_count > 125 || write_count < 1 || write_count > 121 || pdu[9] != write_count * 2)
                return refuse(Exception::illegal_value);
            if (read_first + read_count > map.registers() || write_first + write_count > map.registers())
                return refuse(Exception::illegal_address);
            const auto values = pdu.subspan(10);
            if (!values_ok(values)) return refuse(Exception::illegal_value);
            write_block(write_first, values);
            return reply(read_block(read_first, read_count, [&](std::size_t r) { return map.read(r); }));
        }
        default: return refuse(Exception::illegal_function);
    }
}

}  // namespace previs::control
