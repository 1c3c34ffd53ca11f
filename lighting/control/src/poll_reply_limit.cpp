#include "previs/control/poll_reply_limit.hpp"

#include <algorithm>

namespace previs::control {

using Clock = std::chrono::steady_clock;

bool PollReplyLimiter::Bucket::can_take(Clock::time_point now, Clock::duration interval, int burst) const {
    return due <= now || due - now <= (burst - 1) * interval;
}

void PollReplyLimiter::Bucket::take(Clock::time_point now, Clock::duration interval) {
    due = std::max(due, now) + interval;
}

bool PollReplyLimiter::allow(std::uint32_t ip, Clock::time_point now) {
    // The total first: past it, a flood from ever new addresses does not churn the peer table.
    if (!total_.can_take(now, limits_.total_interval, limits_.total_burst)) return false;
    auto peer = std::ranges::find(peers_, ip, &Peer::ip);
    if (peer == peers_.end()) {
        if (peers_.size() < limits_.peers) peer = peers_.insert(peers_.end(), Peer{ip, {}, now});
        else *(peer = std::ranges::min_element(peers_, {}, &Peer::heard)) = Peer{ip, {}, now};
    }
    peer->heard = now;
    if (!peer->bucket.can_take(now, limits_.peer_interval, limits_.peer_burst)) return false;
    peer->bucket.take(now, limits_.peer_interval);
    total_.take(now, limits_.total_interval);
    return true;
}

}  // namespace previs::control
