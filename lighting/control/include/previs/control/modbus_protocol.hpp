// The Modbus TCP register map of previs, as a pure function from one request frame (MBAP header
// + PDU) to its reply: no sockets, no clock of its own, so it is tested from literal byte arrays.
//
// Holding register (u - 1) * 512 + (s - 1) is universe u, slot s (both from 1), values 0..255.
// Coils 0..3: GO, BACK, RELEASE, SNAPSHOT (momentary: writing 1 is a press). Input registers:
// the read-only Status below, in its field order.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "previs/core/dmx.hpp"
#include "previs/core/frame_step.hpp"

namespace previs::control {

inline constexpr std::size_t kMbapSize = 7;      // transaction, protocol, length, unit
inline constexpr std::size_t kMaxAduSize = 260;  // 7 + the largest PDU (253)

enum class Coil : std::uint8_t { go = 0, back = 1, release = 2, snapshot = 3 };
inline constexpr int kCoilCount = 4;
inline constexpr std::string_view coil_name(Coil c) {
    constexpr std::string_view names[kCoilCount] = {"go", "back", "release", "snapshot"};
    return names[static_cast<int>(c)];
}

// The presses among `coils`, in order, as the frame step takes them (SNAPSHOT is not playback's:
// its caller renders a snapshot).
std::vector<PlaybackPress> playback_presses(std::span<const Coil> coils);

// Modbus exception codes used by the map.
enum class Exception : std::uint8_t {
    none = 0,
    illegal_function = 1,
    illegal_address = 2,
    illegal_value = 3,
};

// The input registers, in order (each clamped to 0..65535).
struct Status {
    std::uint32_t frames_rendered = 0;
    std::uint32_t last_frame_us = 0;
    std::uint32_t clients = 0;
    std::uint32_t requests = 0;
    std::uint32_t refused = 0;
    std::uint32_t last_snapshot = 0;        // number of the last snapshot-NNNN.png written
    std::uint32_t snapshots_coalesced = 0;  // SNAPSHOT presses refused: one was pending already
};
inline constexpr int kStatusRegisters = 7;

// Where a stream's first frame ends. A length field outside 2..254 or a protocol id other
// than 0 cannot be resynchronised: the connection is to be closed.
struct FrameScan {
    enum Kind { incomplete, complete, malformed } kind = incomplete;
    std::size_t size = 0;  // complete: bytes of the frame
};
FrameScan scan_frame(std::span<const std::uint8_t> stream);

struct Handled {
    bool malformed = false;           // the caller closes the connection; reply is empty
    std::vector<std::uint8_t> reply;  // the full reply frame
    Exception exception = Exception::none;
    bool wrote = false;                     // universes changed
    std::array<int, kCoilCount> presses{};  // coil presses in this request, by Coil
};

// Validates one whole frame and, only if all of it is acceptable, applies it to `universes`
// (universe u at index u - 1), stamping each written universe with `now`. The unit id is ignored.
Handled handle(std::span<const std::uint8_t> frame, std::span<Universe> universes, const Status& status,
               std::chrono::steady_clock::time_point now);

}  // namespace previs::control
