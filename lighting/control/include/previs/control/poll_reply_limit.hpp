// How often previs answers ArtPoll. A 14-byte ArtPoll is answered with a 239-byte ArtPollReply per
// four ports, so answering every poll would make previs a reflector for a spoofed sender: each
// poller, and all of them together, get a bounded rate of reply bursts (the replies to one poll).
// The time is a parameter, so the tests pass literal times.
#pragma once

#include <cassert>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace previs::control {

struct PollReplyLimits {
    // Per poller (its IP address): one burst a second, three at once. A console polls every
    // 2.5-3 s and Art-Net 4 wants the reply within 3 s, so a console is always answered.
    std::chrono::milliseconds peer_interval{1000};
    int peer_burst = 3;
    // In all: 32 bursts a second, 32 at once (a few dozen consoles and tools polling at once).
    std::chrono::microseconds total_interval{31250};
    int total_burst = 32;
    // Pollers remembered; a new one past this many takes the place of the one heard least lately.
    std::size_t peers = 256;
};

class PollReplyLimiter {
public:
    explicit PollReplyLimiter(PollReplyLimits limits = {}) : limits_(limits) {
        assert(limits.peer_burst >= 1 && limits.total_burst >= 1 && limits.peers >= 1);
    }

    // Whether the poll `ip` sent at `now` is answered. A poll answered spends one burst of the
    // poller's and one of the total; a poll refused spends nothing.
    bool allow(std::uint32_t ip, std::chrono::steady_clock::time_point now);

    std::size_t peers() const { return peers_.size(); }

private:
    // A token bucket as its "theoretical arrival time" (GCRA): a burst is allowed while `due` is
    // at most (burst - 1) intervals ahead of now; each allowed one moves it an interval on.
    struct Bucket {
        std::chrono::steady_clock::time_point due{};
        bool can_take(std::chrono::steady_clock::time_point now, std::chrono::steady_clock::duration interval,
                      int burst) const;
        void take(std::chrono::steady_clock::time_point now, std::chrono::steady_clock::duration interval);
    };
    struct Peer {
        std::uint32_t ip = 0;
        Bucket bucket;
        std::chrono::steady_clock::time_point heard{};
    };

    PollReplyLimits limits_;
    Bucket total_;
    std::vector<Peer> peers_;  // at most limits_.peers; a scan of a few kilobytes
};

}  // namespace previs::control
