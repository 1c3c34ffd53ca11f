// When the network benchmarks' consoles send: idle and loaded blocks of frames alternate, so that
// drift affects both alike. The render loop opens a loaded block; each console's thread runs its
// sender (previs::control's, on its own 44 Hz schedule) through the block, from the block's start
// plus the console's own offset; the loop closes the block once every console has finished the
// refresh it was in and its sender has returned.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>

#include "previs/control/modbus_sender.hpp"

namespace previs::bench {

class LoadBlocks {
public:
    using Clock = std::chrono::steady_clock;

    // The render loop's side.
    void open(Clock::time_point start);
    void close();  // returns once every console in the block has called done()

    // A console's side. Waits for a block after the one numbered `seen` (updated); its start, or
    // nullopt once `stop` is requested.
    std::optional<Clock::time_point> wait(std::stop_token stop, std::uint64_t& seen);
    void done();
    // The real clock, whose sleeps end early when the block closes; and whether it has.
    control::SenderClock clock(std::stop_token stop);
    std::function<bool()> closed(std::stop_token stop);

private:
    std::mutex mutex_;
    std::condition_variable_any changed_;
    bool open_ = false;
    std::uint64_t block_ = 0;  // the last opened, from 1
    Clock::time_point start_;
    int active_ = 0;  // consoles inside the block
};

}  // namespace previs::bench
