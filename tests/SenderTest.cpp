// The console's 44 Hz sender over real loopback sockets, on a clock the test moves: every frame
// at n / 44 s, the server's slots holding the last frame, refusals counted once per kind, and a
// server that is not there yet, goes away and comes back. No real waiting: sleeping moves the clock.
#include <gtest/gtest.h>

#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "loopback_server.hpp"
#include "previs/control/modbus_sender.hpp"
#include "previs/control/modbus_server.hpp"
#include "rig_builders.hpp"

namespace previs::control {
namespace {

using namespace std::chrono_literals;
using Clock = SenderClock::Clock;

// A clock that moves only when the sender sleeps; `on_sleep` runs each time, at the new time.
struct MovedClock {
    Clock::time_point start = Clock::time_point{} + 1000s;
    Clock::time_point now = start;
    std::function<void(Clock::duration)> on_sleep;  // the time since start

    SenderClock clock() {
        return {[this] { return now; },
                [this](Clock::time_point t) {
                    if (t > now) now = t;
                    if (on_sleep) on_sleep(now - start);
                }};
    }
};

struct Lines {
    std::vector<std::string> progress, problems;
    SenderOutput output() {
        return {[this](const std::string& l) { progress.push_back(l); },
                [this](const std::string& l) { problems.push_back(l); }};
    }
};

// One-channel dimmers: 101 at slot 1 of universe 1, 102 at slot 2 of universe `universe_102`.
Rig two_dimmers(int universe_102 = 1) {
    Rig rig;
    rig.types.push_back(previs::test::dimmer_type());
    Fixture a;
    a.number = 101;
    a.mode = "1ch";
    a.address = 1;
    Fixture b = a;
    b.number = 102;
    b.universe = universe_102;
    b.address = 2;
    rig.fixtures = {a, b};
    return rig;
}

// Both dimmers at t (seconds, clamped to 1), so a frame's time can be read back from a slot; the
// times asked for are kept.
SenderStream ramp(std::vector<double>& asked, double duration_s) {
    return {"ramp",
            {0, 1},
            [&asked](double t) {
                asked.push_back(t);
                FixtureState s;
                s.dimmer = float(std::min(t, 1.0));
                const ChaseLook look{s, param_bit(Param::Dimmer)};
                return std::vector<ChaseLook>{look, look};
            },
            duration_s};
}

// One universe: what the senders here write.
std::unique_ptr<Server> serve(int port) { return test::start_server(port, 1); }

class SenderTest : public testing::Test {
protected:
    void SetUp() override { std::signal(SIGPIPE, SIG_IGN); }  // a server gone is a failed write
};

TEST_F(SenderTest, EveryFrameOnItsScheduleOverLoopback) {
    const Rig rig = two_dimmers();
    auto server = serve(0);
    ASSERT_TRUE(server);
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 0.5), "127.0.0.1", server->port());
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    EXPECT_EQ(sender.header(), "ramp: 2 fixtures (101-102) in universe 1 at 44 Hz to " + where);
    MovedClock clock;
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [] { return false; });
    // Frames 0..21 at n / 44 s (in whole nanoseconds); frame 22 would be at 0.5 s, the end.
    ASSERT_EQ(asked.size(), 22u);
    for (std::size_t n = 0; n < asked.size(); ++n)
        EXPECT_EQ(asked[n], double(long(n) * 1'000'000'000L / 44) / 1e9) << n;
    EXPECT_EQ(stats.frames, 22u);
    EXPECT_EQ(stats.requests, 44u);  // a write per fixture's footprint
    EXPECT_TRUE(stats.answered);
    EXPECT_TRUE(lines.progress.empty());
    EXPECT_TRUE(lines.problems.empty());
    // The last frame, t = 21/44: 0.477 of 255.
    const std::vector<Universe> universes = server->snapshot();
    EXPECT_EQ(universes[0].slots[0], 122);
    EXPECT_EQ(universes[0].slots[1], 122);
    EXPECT_EQ(sender.summary(stats),
              "ramp stopped: 22 frames, 44 requests, 0 refused (0 illegal data address, "
              "0 illegal data value, 0 illegal function), 0 reconnects");
}

TEST_F(SenderTest, StopsWhenAsked) {
    auto server = serve(0);
    ASSERT_TRUE(server);
    const Rig rig = two_dimmers();
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 0), "127.0.0.1", server->port());  // no end of its own
    MovedClock clock;
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [&] { return clock.now - clock.start >= 1s; });
    EXPECT_EQ(stats.frames, 44u);
}

// Head 102 in universe 2 of a server with one: every one of its writes is refused, said once.
TEST_F(SenderTest, RefusalsAreCountedAndSaidOncePerKind) {
    auto server = serve(0);
    ASSERT_TRUE(server);
    const Rig rig = two_dimmers(2);
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 0.25), "127.0.0.1", server->port());
    MovedClock clock;
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [] { return false; });
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    EXPECT_EQ(stats.frames, 11u);
    EXPECT_EQ(stats.requests, 22u);
    EXPECT_EQ(stats.refused[0], 11u);
    EXPECT_EQ(stats.refusals(), 11u);
    EXPECT_EQ(lines.problems, std::vector<std::string>{"fixture 102 refused: " + where +
                                                       ": write 1 registers at 513: Illegal data address"});
    EXPECT_EQ(sender.summary(stats),
              "ramp stopped: 11 frames, 22 requests, 11 refused (11 illegal data address, "
              "0 illegal data value, 0 illegal function), 0 reconnects");
    EXPECT_EQ(refusal_of("x: Connection reset by peer"), std::nullopt);
}

// A start given ahead of now: connected at once, frame 0 waits for it, and the duration runs from it.
TEST_F(SenderTest, StartsWhereAsked) {
    auto server = serve(0);
    ASSERT_TRUE(server);
    const Rig rig = two_dimmers();
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 0.25), "127.0.0.1", server->port());
    MovedClock clock;
    std::vector<Clock::duration> sent_at;
    clock.on_sleep = [&](Clock::duration since) { sent_at.push_back(since); };
    Lines lines;
    const SenderStats stats = sender.run(
        clock.clock(), lines.output(), [] { return false; }, clock.start + 1s);
    EXPECT_EQ(stats.frames, 11u);
    ASSERT_EQ(asked.size(), 11u);
    EXPECT_EQ(asked.front(), 0.0);
    ASSERT_FALSE(sent_at.empty());
    EXPECT_EQ(sent_at.front(), 1s);  // the first sleep: until frame 0
    EXPECT_EQ(clock.now - clock.start, 1s + std::chrono::nanoseconds(10 * 1'000'000'000L / 44));
}

// A bench's extras: its writes after the footprints, each request told of before it goes out and
// once accepted; a refused one of its own named by universe and slot, not by a fixture.
TEST_F(SenderTest, ExtrasWriteAfterTheFootprintsAndHearOfEachRequest) {
    auto server = serve(0);
    ASSERT_TRUE(server);
    const Rig rig = two_dimmers();
    std::vector<double> asked;
    std::vector<std::string> heard;
    StreamExtras extras;
    extras.writes = [](double) {
        return std::vector<FootprintWrite>{{.universe = 1, .slot = 100, .values = {7, 8}},
                                           {.universe = 2, .slot = 1, .values = {1}}};  // past the server's one
    };
    const auto hear = [&](std::string what, int u, int slot) {
        heard.push_back(what + " " + std::to_string(u) + "." + std::to_string(slot));
    };
    extras.sending = [&](int u, int slot) { hear("send", u, slot); };
    extras.accepted = [&](int u, int slot) { hear("ok", u, slot); };
    const Sender sender(rig, ramp(asked, 0.25), "127.0.0.1", server->port(), extras);
    MovedClock clock;
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [] { return false; });
    EXPECT_EQ(stats.frames, 11u);
    EXPECT_EQ(stats.requests, 44u);
    EXPECT_EQ(stats.refused[0], 11u);
    ASSERT_EQ(heard.size(), 11u * 7);
    EXPECT_EQ(std::vector<std::string>(heard.begin(), heard.begin() + 7),
              (std::vector<std::string>{"send 1.1", "ok 1.1", "send 1.2", "ok 1.2", "send 1.100", "ok 1.100",
                                        "send 2.1"}));
    EXPECT_EQ(lines.problems,
              std::vector<std::string>{"universe 2 slot 1 refused: 127.0.0.1:" + std::to_string(server->port()) +
                                       ": write 1 registers at 512: Illegal data address"});
    const std::vector<Universe> universes = server->snapshot();
    EXPECT_EQ(universes[0].slots[99], 7);
    EXPECT_EQ(universes[0].slots[100], 8);
}

// No server for the first second (attempts every 0.5 s), one from 1 s to 2 s, none until 2.5 s,
// then one again until the end at 4 s: the frames due while away are skipped, not sent late.
TEST_F(SenderTest, WaitsForTheServerAndReconnectsWhenItComesBack) {
    const int port = serve(0)->port();  // a port nobody listens on now
    const Rig rig = two_dimmers();
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 4.0), "127.0.0.1", port);
    const std::string where = "127.0.0.1:" + std::to_string(port);
    std::unique_ptr<Server> server;
    int starts = 0;
    MovedClock clock;
    clock.on_sleep = [&](Clock::duration since) {
        const bool up = (since >= 1s && since < 2s) || since >= 2.5s;
        if (up && !server) {
            server = serve(port);
            ++starts;
        } else if (!up && server) {
            server.reset();
        }
    };
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [] { return false; });
    EXPECT_EQ(starts, 2);
    EXPECT_EQ(lines.progress,
              (std::vector<std::string>{"waiting for " + where, "connected to " + where, "reconnected to " + where}));
    EXPECT_EQ(lines.problems, std::vector<std::string>{where + ": connection lost; reconnecting"});
    // Frames 44..87 (1 s to 2 s), frame 88 lost with the server, then 110..175 (2.5 s to 4 s).
    EXPECT_EQ(stats.frames, 44u + 66u);
    EXPECT_EQ(stats.requests, 2 * (44u + 66u));
    EXPECT_EQ(stats.reconnects, 1u);
    ASSERT_FALSE(asked.empty());
    EXPECT_DOUBLE_EQ(asked.front(), 1.0);
    EXPECT_EQ(asked.back(), double(175 * 1'000'000'000L / 44) / 1e9);
}

TEST_F(SenderTest, NoServerAtAll) {
    const int port = serve(0)->port();
    const Rig rig = two_dimmers();
    std::vector<double> asked;
    const Sender sender(rig, ramp(asked, 2.0), "127.0.0.1", port);
    MovedClock clock;
    int attempts = 0;
    clock.on_sleep = [&](Clock::duration) { ++attempts; };
    Lines lines;
    const SenderStats stats = sender.run(clock.clock(), lines.output(), [] { return false; });
    EXPECT_FALSE(stats.answered);
    EXPECT_EQ(stats.frames, 0u);
    EXPECT_TRUE(asked.empty());
    EXPECT_EQ(attempts, 4);  // slept before the attempts at 0.5, 1 and 1.5 s, and until the end
    EXPECT_EQ(lines.progress, std::vector<std::string>{"waiting for 127.0.0.1:" + std::to_string(port)});
}

}  // namespace
}  // namespace previs::control
