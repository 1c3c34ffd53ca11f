// Literal Art-Net and sACN packets, byte by byte as on the wire, that the packet tests and the
// fuzzer's corpus (NetworkFuzzTest) start from.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace previs::control::test {

using Bytes = std::vector<std::uint8_t>;

// ArtDmx to port-address 1:2:1 (SubUni 0x21, Net 0x01), sequence 5, four slots.
inline const Bytes kArtDmx{'A',  'r',  't',  '-',  'N',  'e',  't',  0,  0x00, 0x50, 0x00,
                           0x0E, 0x05, 0x00, 0x21, 0x01, 0x00, 0x04, 10, 20,   30,   40};
inline const Bytes kArtPoll{'A', 'r', 't', '-', 'N', 'e', 't', 0, 0x00, 0x20, 0x00, 0x0E, 0x00, 0x00};
inline const Bytes kArtSync{'A', 'r', 't', '-', 'N', 'e', 't', 0, 0x00, 0x52, 0x00, 0x0E, 0x00, 0x00};

// An Art-Net 4 ArtPoll in Targeted Mode (Flags 0x20) for net 1: TargetPortAddressTop 0x01FF, then
// TargetPortAddressBottom 0x0100 (big endian), EstaMan and Oem 0.
inline const Bytes kTargetedPollNet1{'A',  'r',  't',  '-',  'N',  'e',  't',  0,    0x00, 0x20, 0x00,
                                     0x0E, 0x20, 0x00, 0x01, 0xFF, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00};

// An E1.31 data packet, literal: universe 7, priority 100, sequence 1, source "Console A", 4 slots.
inline Bytes sacn_literal() {
    Bytes p{
        0x00, 0x10, 0x00, 0x00, 'A',  'S',  'C',  '-',
        'E',  '1',  '.',  '1',  '7',  0,    0,    0,  // preamble, ACN id
        0x70, 0x72, 0x00, 0x00, 0x00, 0x04,           // root: 114 bytes, data
        0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,
        0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E, 0x0F, 0x10,  // CID
        0x70, 0x5C, 0x00, 0x00, 0x00, 0x02,              // framing: 92 bytes, data
    };
    const std::string name = "Console A";
    Bytes source_name(64, 0);
    std::copy(name.begin(), name.end(), source_name.begin());
    p.insert(p.end(), source_name.begin(), source_name.end());
    p.insert(p.end(),
             {100, 0x00, 0x00, 0x01, 0x00, 0x00, 0x07});  // priority, sync address, sequence, options, universe
    p.insert(p.end(), {0x70, 0x0F, 0x02, 0xA1, 0x00, 0x00, 0x00, 0x01, 0x00, 0x05,  // DMP: 15 bytes, 1 + 4 values
                       0x00, 10, 20, 30, 40});                                      // start code, slots
    return p;
}

// An E1.31 synchronisation packet (the root's extended vector 0x08, framing vector 0x01):
// sequence 5, synchronisation address 7. Well formed E1.31 that carries no DMX.
inline const Bytes kSacnSync{0x00, 0x10, 0x00, 0x00, 'A',  'S',  'C',  '-',  'E',  '1',  '.',  '1',  '7',
                             0,    0,    0,    0x70, 0x21, 0x00, 0x00, 0x00, 0x08, 0x01, 0x02, 0x03, 0x04,
                             0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E, 0x0F, 0x10, 0x70,
                             0x0B, 0x00, 0x00, 0x00, 0x01, 0x05, 0x00, 0x07, 0x00, 0x00};

}  // namespace previs::control::test
