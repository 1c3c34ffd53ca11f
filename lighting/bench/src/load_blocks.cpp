#include "load_blocks.hpp"

namespace previs::bench {

void LoadBlocks::open(Clock::time_point start) {
    {
        std::lock_guard lock(mutex_);
        open_ = true;
        ++block_;
        start_ = start;
    }
    changed_.notify_all();
}

void LoadBlocks::close() {
    std::unique_lock lock(mutex_);
    open_ = false;
    changed_.notify_all();
    changed_.wait(lock, [&] { return active_ == 0; });
}

std::optional<LoadBlocks::Clock::time_point> LoadBlocks::wait(std::stop_token stop, std::uint64_t& seen) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait(lock, stop, [&] { return open_ && block_ > seen; })) return std::nullopt;
    seen = block_;
    ++active_;
    return start_;
}

void LoadBlocks::done() {
    {
        std::lock_guard lock(mutex_);
        --active_;
    }
    changed_.notify_all();
}

control::SenderClock LoadBlocks::clock(std::stop_token stop) {
    return {[] { return Clock::now(); },
            [this, stop](Clock::time_point t) {
                std::unique_lock lock(mutex_);
                changed_.wait_until(lock, stop, t, [&] { return !open_; });
            }};
}

std::function<bool()> LoadBlocks::closed(std::stop_token stop) {
    return [this, stop] {
        std::lock_guard lock(mutex_);
        return !open_ || stop.stop_requested();
    };
}

}  // namespace previs::bench
