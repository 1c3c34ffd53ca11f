// The simulated console's sender: the looks of some fixtures as a function of time (a chase, a
// cue list played console-side), sent as their DMX footprints at 44 Hz on a steady schedule,
// riding out a server that is not there yet or goes away, and counting refusals by kind. The
// clock and the waits are injected, so tests run the schedule on a clock they move.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "previs/control/chase.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/rig.hpp"

namespace previs::control {

// At most one connection attempt this often, however fast connections fail or drop.
inline constexpr std::chrono::milliseconds kReconnectEvery{500};

// What the sender sends.
struct SenderStream {
    std::string name;                                       // "chase figure8", "play cues.json"
    std::vector<std::size_t> fixtures;                      // indices into the rig
    std::function<std::vector<ChaseLook>(double t)> looks;  // one per `fixtures`, t from the start
    double duration_s = 0.0;                                // > 0: stop then; else run until stopped
};

// What a benchmark adds to a stream, each part optional: writes of its own after the looks'
// footprints (whole universes, a marker to time them by; their `fixture` is not used), and word
// of each write or packet just before it goes out and, over Modbus, once the server has accepted
// it. An Art-Net or sACN packet is a whole universe, its word slot 1; a stream's end is no frame's.
struct StreamExtras {
    std::function<std::vector<FootprintWrite>(double t)> writes;
    std::function<void(int universe, int slot)> sending;
    std::function<void(int universe, int slot)> accepted;  // Modbus only
};

// The refusals counted, by the Modbus exception the server answered with; the last is every
// other exception.
inline constexpr std::size_t kRefusalKinds = 4;
inline constexpr std::array<const char*, kRefusalKinds> kRefusalNames{"illegal data address", "illegal data value",
                                                                      "illegal function", "other exception"};
// Which refusal a failed request's message reports (Client's messages end with modbus_strerror's
// text), nullopt where it is no Modbus exception but the connection failing.
std::optional<std::size_t> refusal_of(const std::string& message);

struct SenderStats {
    std::uint64_t frames = 0;    // sent whole
    std::uint64_t requests = 0;  // answered, refusals included
    std::uint64_t reconnects = 0;
    std::array<std::uint64_t, kRefusalKinds> refused{};
    bool answered = false;  // the server answered at least once

    std::uint64_t refusals() const;
};

struct SenderClock {
    using Clock = std::chrono::steady_clock;
    std::function<Clock::time_point()> now;
    std::function<void(Clock::time_point)> sleep_until;

    static SenderClock steady();  // the real clock and real sleeps
};

// The DMX refresh both console senders keep (this one and DmxSender): frame n is due at
// start + n / kDmxRefreshHz, computed from n (not accumulated), and the stream ends duration_s
// after its start (0: never).
struct RefreshSchedule {
    using Clock = SenderClock::Clock;

    RefreshSchedule(Clock::time_point start, double duration_s);

    Clock::time_point frame_time(long n) const;
    long frames_by(Clock::time_point t) const;  // the first frame due at or after t
    double seconds(long n) const;               // frame n's time since the start

    Clock::time_point start, end;
};

// Lines for the operator: progress ("waiting for", "connected to", "reconnected to") and
// problems (a lost connection, the first refusal of each kind).
struct SenderOutput {
    std::function<void(const std::string&)> progress;
    std::function<void(const std::string&)> problem;
};

class Sender {
public:
    // `rig` (the show's patch) outlives the sender.
    Sender(const Rig& rig, SenderStream stream, std::string host, int port, StreamExtras extras = {});

    // "chase figure8: 4 fixtures (101-104) in universe 1 at 44 Hz to HOST:PORT"
    std::string header() const;
    // Frame n goes out at start + n / 44 s whatever the previous ones took; a frame that falls
    // more than one behind (a stalled server) is skipped, never sent in a burst. Away from the
    // server the frames stand still but the clock does not: both end the stream. Runs until the
    // stream's duration has passed or `stopped()`. The start is now, or `start` (a bench's
    // consoles keep their block's schedule however late their threads woke; connected already).
    SenderStats run(const SenderClock& clock, const SenderOutput& out, const std::function<bool()>& stopped,
                    std::optional<SenderClock::Clock::time_point> start = {}) const;
    // "chase figure8 stopped: 44 frames, 176 requests, 0 refused (0 illegal data address, ...), 0 reconnects"
    std::string summary(const SenderStats& stats) const;
    // "HOST:PORT"
    const std::string& where() const { return where_; }

private:
    const Rig& rig_;
    SenderStream stream_;
    StreamExtras extras_;
    std::string host_;
    int port_;
    std::string where_;
};

}  // namespace previs::control
