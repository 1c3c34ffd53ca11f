#include "previs/control/modbus_sender.hpp"

#include <modbus.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <thread>

#include "previs/control/modbus_client.hpp"
#include "previs/core/fixture_numbers.hpp"

namespace previs::control {

namespace {

// The exceptions of the first kinds, in the order of kRefusalNames.
constexpr std::array<int, kRefusalKinds - 1> kRefusalCodes{EMBXILADD, EMBXILVAL, EMBXILFUN};

}  // namespace

std::optional<std::size_t> refusal_of(const std::string& message) {
    const auto ends_with = [&](int code) { return message.ends_with(std::string(": ") + modbus_strerror(code)); };
    for (std::size_t i = 0; i < kRefusalCodes.size(); ++i)
        if (ends_with(kRefusalCodes[i])) return i;
    for (const int code : {EMBXSFAIL, EMBXACK, EMBXSBUSY, EMBXNACK, EMBXMEMPAR, EMBXGPATH, EMBXGTAR})
        if (ends_with(code)) return kRefusalKinds - 1;
    return std::nullopt;
}

std::uint64_t SenderStats::refusals() const {
    std::uint64_t n = 0;
    for (const std::uint64_t r : refused) n += r;
    return n;
}

SenderClock SenderClock::steady() {
    return {[] { return Clock::now(); }, [](Clock::time_point t) { std::this_thread::sleep_until(t); }};
}

Sender::Sender(const Rig& rig, SenderStream stream, std::string host, int port, StreamExtras extras)
    : rig_(rig),
      stream_(std::move(stream)),
      extras_(std::move(extras)),
      host_(std::move(host)),
      port_(port),
      where_(host_ + ":" + std::to_string(port_)) {}

std::string Sender::header() const {
    std::vector<int> numbers;
    std::set<int> universes;
    for (const std::size_t i : stream_.fixtures) {
        numbers.push_back(rig_.fixtures[i].number);
        universes.insert(rig_.fixtures[i].universe);
    }
    std::string universe_list;
    for (const int u : universes) universe_list += (universe_list.empty() ? "" : ", ") + std::to_string(u);
    const std::size_t n = stream_.fixtures.size();
    return stream_.name + ": " + std::to_string(n) + (n == 1 ? " fixture (" : " fixtures (") +
           format_fixture_numbers(numbers) + ") in universe" + (universes.size() == 1 ? " " : "s ") + universe_list +
           " at " + std::to_string(kDmxRefreshHz) + " Hz to " + where_;
}

RefreshSchedule::RefreshSchedule(Clock::time_point start_, double duration_s)
    : start(start_),
      end(duration_s > 0
              ? start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s))
              : Clock::time_point::max()) {}

RefreshSchedule::Clock::time_point RefreshSchedule::frame_time(long n) const {
    return start + std::chrono::nanoseconds(n * 1'000'000'000L / kDmxRefreshHz);
}

long RefreshSchedule::frames_by(Clock::time_point t) const {
    const long ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t - start).count();
    return (ns * kDmxRefreshHz + 999'999'999L) / 1'000'000'000L;
}

double RefreshSchedule::seconds(long n) const { return std::chrono::duration<double>(frame_time(n) - start).count(); }

SenderStats Sender::run(const SenderClock& clock, const SenderOutput& out, const std::function<bool()>& stopped,
                        std::optional<SenderClock::Clock::time_point> start_at) const {
    const RefreshSchedule schedule(start_at.value_or(clock.now()), stream_.duration_s);
    const auto end = schedule.end;

    SenderStats stats;
    std::optional<Client> client;
    bool waiting = false;  // "waiting for" said, nothing answered yet
    bool lost = false;     // "connection lost" said, nothing answered since
    long next = 0;         // the next frame's number
    auto next_attempt = clock.now();
    // An answer, refusals included, is what shows the connection works: a peer that accepts and
    // then closes (one outside --allow) is not taken for a server that came back.
    const auto on_answer = [&] {
        ++stats.requests;
        if (lost) {
            out.progress("reconnected to " + where_);
            ++stats.reconnects;
        } else if (waiting) {
            out.progress("connected to " + where_);
        }
        stats.answered = true;
        lost = waiting = false;
    };
    while (!stopped() && schedule.frame_time(next) < end && clock.now() < end) {
        if (!client) {
            if (clock.now() < next_attempt) {
                clock.sleep_until(std::min(next_attempt, end));
                continue;
            }
            next_attempt = clock.now() + kReconnectEvery;
            auto connected = Client::connect(host_, port_);
            if (!connected) {
                if (!stats.answered && !waiting) out.progress("waiting for " + where_);
                waiting = !stats.answered;
                continue;
            }
            client = std::move(*connected);
            // The stream's time kept running while away: go on with the frame due now, not with
            // a burst of the ones missed.
            next = std::max(next, schedule.frames_by(clock.now()));
            continue;
        }
        clock.sleep_until(schedule.frame_time(next));
        if (stopped()) break;
        const double t = schedule.seconds(next);
        std::vector<FootprintWrite> writes = chase_writes(rig_, stream_.fixtures, stream_.looks(t));
        const std::size_t footprints = writes.size();
        if (extras_.writes) std::ranges::move(extras_.writes(t), std::back_inserter(writes));
        bool sent_all = true;
        for (std::size_t k = 0; k < writes.size(); ++k) {
            const FootprintWrite& w = writes[k];
            if (extras_.sending) extras_.sending(w.universe, w.slot);
            const auto sent = client->write_registers(Client::register_of(w.universe, w.slot), w.values);
            if (sent) {
                on_answer();
                if (extras_.accepted) extras_.accepted(w.universe, w.slot);
                continue;
            }
            if (const auto kind = refusal_of(sent.error().message)) {
                on_answer();
                if (stats.refused[*kind]++ == 0)
                    out.problem((k < footprints
                                     ? "fixture " + std::to_string(rig_.fixtures[w.fixture].number)
                                     : "universe " + std::to_string(w.universe) + " slot " + std::to_string(w.slot)) +
                                " refused: " + sent.error().message);
                continue;
            }
            if (!lost && !waiting) out.problem(where_ + ": connection lost; reconnecting");
            lost = !waiting;
            client.reset();
            sent_all = false;
            break;
        }
        if (sent_all) ++stats.frames;
        ++next;
        // Fallen behind by more than a frame (a stalled server): skip, never burst.
        next = std::max(next, schedule.frames_by(clock.now()) - 1);
    }
    return stats;
}

std::string Sender::summary(const SenderStats& stats) const {
    std::string text = stream_.name + " stopped: " + std::to_string(stats.frames) + " frames, " +
                       std::to_string(stats.requests) + " requests, " + std::to_string(stats.refusals()) + " refused (";
    for (std::size_t i = 0; i < kRefusalKinds; ++i) {
        if (i + 1 == kRefusalKinds && stats.refused[i] == 0) break;  // other exceptions only where there were any
        text += (i > 0 ? ", " : "") + std::to_string(stats.refused[i]) + " " + kRefusalNames[i];
    }
    return text + "), " + std::to_string(stats.reconnects) + (stats.reconnects == 1 ? " reconnect" : " reconnects");
}

}  // namespace previs::control
