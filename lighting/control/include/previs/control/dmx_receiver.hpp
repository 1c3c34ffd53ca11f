// What previs does with each Art-Net and sACN datagram, without the sockets: the packet parsed,
// mapped onto a previs universe, its source tracked (sequence, termination, ArtSync, timeout) and
// the universe's sources merged (merge_sources). Fed datagrams and the time by the I/O thread
// (NetInput) or by a test; it answers an ArtPoll with the replies to send back.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "previs/control/artnet.hpp"
#include "previs/control/e131.hpp"
#include "previs/control/poll_reply_limit.hpp"
#include "previs/control/source_merge.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/show.hpp"

namespace previs::control {

enum class Protocol { artnet, sacn };
const char* protocol_name(Protocol protocol);  // "Art-Net", "sACN"

// After an ArtSync, a source's ArtDmx waits for the next one; after this long without one the
// source is asynchronous again (Art-Net 4).
inline constexpr std::chrono::seconds kArtSyncHold{4};
// Sources tracked per universe (both protocols together, Art-Net at priority 100). A newcomer to a
// full table takes the place of the lowest priority, of those the one silent longest, unless every
// source there has a higher priority than it: then it is refused (counted) until one goes.
inline constexpr std::size_t kMaxSourcesPerUniverse = 16;
// Art-Net senders holding their ArtDmx for ArtSync; a further one makes the one whose hold ends
// first asynchronous again.
inline constexpr std::size_t kMaxSyncedSenders = 64;
// The previs universes a network input can drive (as the Modbus server's --universes).
inline constexpr int kMaxNetworkUniverse = kMaxInputUniverse;

struct ArtNetPort {
    PortAddress address;
    int universe = 1;  // the previs universe
    bool operator==(const ArtNetPort&) const = default;
};

// Which universes each protocol drives.
struct UniverseMap {
    std::vector<ArtNetPort> artnet{};  // empty: no Art-Net
    std::vector<int> sacn{};           // E1.31 universe = previs universe; empty: no sACN
    bool operator==(const UniverseMap&) const = default;
};

// "--artnet 0:0:1=2": Art-Net port-address 0:0:1 drives previs universe 2. The message names the
// option and the value: "--artnet: \"0:16:1=2\": sub-net 16 is not 0..15".
Result<ArtNetPort> parse_artnet_port(const std::string& text);
// "--sacn 3" or "--sacn 1-4": "--sacn: \"0\": universe 0 is not 1..128".
Result<std::vector<int>> parse_sacn_universes(const std::string& text);

struct SourceInfo {
    Protocol protocol = Protocol::sacn;
    std::string name;     // sACN: its source name; Art-Net: "Art-Net A.B.C.D"
    std::string address;  // "A.B.C.D:PORT"
    int universe = 1;     // the previs universe
    int priority = 100;
    std::uint64_t packets = 0;
    double packets_per_s = 0;
    std::chrono::steady_clock::time_point last{};  // its last packet applied (or held for sync)
};

struct ReceiverStats {
    std::uint64_t datagrams = 0;
    std::uint64_t applied = 0;               // data packets merged into a universe
    std::uint64_t malformed = 0;             // refused: not a packet of the protocol, truncated, bad field
    std::uint64_t not_mapped = 0;            // data for a universe previs does not listen to
    std::uint64_t out_of_sequence = 0;       // sACN: a sequence number that went back (discarded)
    std::uint64_t preview = 0;               // sACN: preview data (ignored)
    std::uint64_t other_start_code = 0;      // sACN: not DMX (start code != 0; ignored)
    std::uint64_t extended = 0;              // sACN: synchronisation and discovery packets (ignored)
    std::uint64_t terminated = 0;            // sACN: streams terminated by their source
    std::uint64_t timed_out = 0;             // sources dropped after their timeout
    std::uint64_t sources_refused = 0;       // data from a newcomer to a full table of higher priorities
    std::uint64_t sources_evicted = 0;       // sources (and held ArtDmx) that made room for a newcomer
    std::uint64_t polls = 0;                 // ArtPoll answered
    std::uint64_t poll_replies_dropped = 0;  // ArtPoll unanswered: past the reply rate limit (PollReplyLimits)
    std::uint64_t polls_for_others = 0;      // targeted ArtPoll whose range holds none of previs's ports (unanswered)
    std::uint64_t syncs = 0;                 // ArtSync honoured
    std::string last_refusal;                // the last malformed packet's message, with its sender
};

class DmxReceiver {
public:
    DmxReceiver(UniverseMap map, std::array<std::uint8_t, 4> own_ip, std::string name = "previs",
                PollReplyLimits poll_limits = {});

    // One datagram from `from_ip` (host byte order):`from_port`, received at `now`. Returns the
    // datagrams to send back to its address (ArtPollReplies, within the reply rate limit).
    std::vector<std::vector<std::uint8_t>> receive(Protocol protocol, std::span<const std::uint8_t> datagram,
                                                   std::uint32_t from_ip, std::uint16_t from_port,
                                                   std::chrono::steady_clock::time_point now);
    // Drops the sources silent past their timeout and re-merges their universes.
    void expire(std::chrono::steady_clock::time_point now);

    // Universe u at index u - 1, up to the highest mapped; unwritten ones have no `updated`.
    const std::vector<Universe>& universes() const { return universes_; }
    std::vector<SourceInfo> sources() const;
    const ReceiverStats& stats() const { return stats_; }
    const UniverseMap& map() const { return map_; }

private:
    struct Source {
        Protocol protocol;
        std::string id;  // sACN: the CID; Art-Net: the sender's IP
        SourceInfo info;
        SourceFrame frame;
        std::optional<std::uint8_t> sequence;  // sACN: the last accepted
        std::chrono::steady_clock::time_point window_start{};
        std::uint64_t window_packets = 0;
    };
    struct PendingDmx {  // ArtDmx held for the source's next ArtSync
        std::uint32_t ip;
        std::uint16_t port;
        int universe;
        std::vector<std::uint8_t> data;
        std::chrono::steady_clock::time_point received;
    };

    void on_artnet(std::span<const std::uint8_t> datagram, std::uint32_t ip, std::uint16_t port,
                   std::chrono::steady_clock::time_point now, std::vector<std::vector<std::uint8_t>>& replies);
    void on_sacn(std::span<const std::uint8_t> datagram, std::uint32_t ip, std::uint16_t port,
                 std::chrono::steady_clock::time_point now);
    // The source's entry, made (room made as kMaxSourcesPerUniverse says) for a newcomer sending at
    // `priority`; nullptr when it is refused.
    Source* source(int universe, Protocol protocol, const std::string& id, int priority,
                   std::chrono::steady_clock::time_point now);
    void apply_artdmx(const PendingDmx& dmx, std::chrono::steady_clock::time_point now);
    void release_held(std::uint32_t ip, std::chrono::steady_clock::time_point now);  // its held frames applied
    void count_packet(Source& s, std::chrono::steady_clock::time_point now);
    void remerge(int universe, std::chrono::steady_clock::time_point now);
    std::vector<std::vector<std::uint8_t>> poll_replies(const std::optional<PortAddressRange>& target) const;

    UniverseMap map_;
    std::array<std::uint8_t, 4> own_ip_;
    std::string name_;
    std::vector<Universe> universes_;
    std::map<int, std::vector<Source>> sources_;                                   // by previs universe
    std::map<std::uint32_t, std::chrono::steady_clock::time_point> synced_until_;  // Art-Net sender IP
    std::vector<PendingDmx> pending_;
    std::vector<SourceFrame> merging_;  // remerge()'s frames
    PollReplyLimiter poll_limiter_;
    ReceiverStats stats_;
};

// "A.B.C.D:PORT" of a host-order address.
std::string endpoint_text(std::uint32_t ip, std::uint16_t port);

}  // namespace previs::control
