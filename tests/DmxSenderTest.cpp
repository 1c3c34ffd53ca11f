// The console over Art-Net and sACN: the whole universes it sends (the chosen fixtures at their
// looks, the others at the show's), and its 44 Hz stream over loopback into NetInput on a clock
// the test moves (sleeping moves it; the receiving is real).
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "previs/control/dmx_sender.hpp"
#include "previs/control/net_input.hpp"
#include "rig_builders.hpp"
#include "net_input_support.hpp"

namespace previs::control {
namespace {

using namespace std::chrono_literals;
using Clock = SenderClock::Clock;

// Dimmers 101 and 102 at slots 1 and 2 of universe 1, 103 at slot 1 of universe 2.
Rig three_dimmers() {
    Rig rig;
    rig.types.push_back(previs::test::dimmer_type());
    for (const auto& [number, universe, address] : {std::tuple{101, 1, 1}, {102, 1, 2}, {103, 2, 1}}) {
        Fixture f;
        f.number = number;
        f.mode = "1ch";
        f.universe = universe;
        f.address = address;
        rig.fixtures.push_back(f);
    }
    return rig;
}

std::vector<FixtureState> at_dimmer(std::initializer_list<float> levels) {
    std::vector<FixtureState> states;
    for (const float level : levels) {
        FixtureState s;
        s.dimmer = level;
        states.push_back(s);
    }
    return states;
}

TEST(DmxSender, WholeUniversesChangeOnlyTheChosenFixtures) {
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.2f, 0.6f, 1.0f});
    const std::vector<std::size_t> chosen{0};
    const std::vector<ChaseLook> looks{{at_dimmer({1.0f})[0], {}}};
    const auto frames = universe_frames(rig, base, chosen, looks);
    ASSERT_EQ(frames.size(), 1u);  // universe 2 holds no chosen fixture: not sent
    const auto& u1 = frames.at(1);
    EXPECT_EQ(u1[0], 255);  // 101 at its look
    EXPECT_EQ(u1[1], 153);  // 102 at the show's 0.6
    EXPECT_EQ(u1[2], 0);
    EXPECT_EQ(artnet_address_of(1), (PortAddress{0, 0, 0}));
    EXPECT_EQ(artnet_address_of(18), (PortAddress{0, 1, 1}));
}

struct MovedClock {
    Clock::time_point start = Clock::time_point{} + 1000s;
    Clock::time_point now = start;
    SenderClock clock() {
        return {[this] { return now; }, [this](Clock::time_point t) { now = std::max(now, t); }};
    }
};

bool wait_for(const std::function<bool()>& condition) {
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    while (!condition()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::yield();
    }
    return true;
}

// 101 at t (clamped to 1) a second into the stream, so the last frame's time shows in its slot.
SenderStream ramp(double seconds) {
    return {"ramp",
            {0},
            [](double t) {
                return std::vector<ChaseLook>{{at_dimmer({float(std::min(t, 1.0))})[0], {}}};
            },
            seconds};
}

TEST(DmxSender, SacnByMulticastThenTerminated) {
    const auto input = test::start_input({.artnet = {}, .sacn = {1}});
    ASSERT_TRUE(input);
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.0f, 0.6f, 1.0f});
    DmxDestination to;
    to.protocol = Protocol::sacn;
    to.port = input->sacn_port();
    to.priority = 120;
    const DmxSender sender(rig, base, ramp(0.5), to);
    EXPECT_EQ(sender.header(), "ramp: 1 fixture (101) in universe 1 at 44 Hz over sACN to 239.255.0.1:" +
                                   std::to_string(to.port) + " (multicast on 127.0.0.1)");
    MovedClock clock;
    const auto stats = sender.run(clock.clock(), [] { return false; });
    ASSERT_TRUE(stats) << stats.error().message;
    EXPECT_EQ(stats->frames, 22u);   // 0.5 s at 44 Hz: frames 0..21
    EXPECT_EQ(stats->packets, 25u);  // and three stream-terminated packets
    EXPECT_EQ(sender.summary(*stats), "ramp stopped: 22 frames, 25 packets over sACN, 0 failed");
    ASSERT_TRUE(wait_for([&] { return input->stats().terminated == 1; }));
    EXPECT_EQ(input->stats().applied, 22u);
    EXPECT_EQ(input->stats().out_of_sequence, 0u);
    EXPECT_EQ(input->snapshot()[0].slots[0], 122);  // the last frame, 21 / 44 s: 0.477 of 255
    EXPECT_EQ(input->snapshot()[0].slots[1], 153);
    EXPECT_EQ(input->snapshot()[0].priority, 120);
    EXPECT_TRUE(input->sources().empty());  // dropped at once, not after 2.5 s
}

TEST(DmxSender, ArtNetToLoopback) {
    const auto input = test::start_input({.artnet = {{{0, 0, 0}, 1}}, .sacn = {}});
    ASSERT_TRUE(input);
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.0f, 0.6f, 1.0f});
    DmxDestination to;
    to.protocol = Protocol::artnet;
    to.port = input->artnet_port();
    const DmxSender sender(rig, base, ramp(0.25), to);
    EXPECT_EQ(sender.header(),
              "ramp: 1 fixture (101) in universe 1 at 44 Hz over Art-Net to port-address 0:0:0 at "
              "127.0.0.1:" +
                  std::to_string(to.port));
    MovedClock clock;
    const auto stats = sender.run(clock.clock(), [] { return false; });
    ASSERT_TRUE(stats);
    EXPECT_EQ(stats->frames, 11u);
    ASSERT_TRUE(wait_for([&] { return input->stats().applied == 11; }));
    EXPECT_EQ(input->snapshot()[0].slots[0], 58);  // 10 / 44 s of 255
    ASSERT_EQ(input->sources().size(), 1u);
    EXPECT_EQ(input->sources()[0].packets, 11u);
}

// A bench's extras: its writes laid over the universes the looks give, adding a universe, and
// each frame's packet told of before it goes out (the stream's end is no frame).
TEST(DmxSender, ExtrasAreLaidOverAndEachFramePacketToldOf) {
    const auto input = test::start_input({.artnet = {}, .sacn = {1, 2}});
    ASSERT_TRUE(input);
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.0f, 0.6f, 1.0f});
    DmxDestination to;
    to.protocol = Protocol::sacn;
    to.port = input->sacn_port();
    std::vector<int> told;
    StreamExtras extras;
    extras.writes = [](double) {
        return std::vector<FootprintWrite>{{.universe = 1, .slot = 10, .values = {42}},
                                           {.universe = 2, .slot = 5, .values = {9}}};
    };
    extras.sending = [&](int universe, int slot) {
        EXPECT_EQ(slot, 1);
        told.push_back(universe);
    };
    const DmxSender sender(rig, base, ramp(0.25), to, extras);
    MovedClock clock;
    const auto stats = sender.run(clock.clock(), [] { return false; });
    ASSERT_TRUE(stats) << stats.error().message;
    EXPECT_EQ(stats->frames, 11u);
    EXPECT_EQ(stats->packets, 22u + 6u);  // and each universe's three stream-terminated packets
    ASSERT_EQ(told.size(), 22u);
    EXPECT_EQ(told[0], 1);
    EXPECT_EQ(told[1], 2);
    ASSERT_TRUE(wait_for([&] { return input->stats().terminated == 2; }));
    const auto universes = input->snapshot();
    EXPECT_EQ(universes[0].slots[0], 58);   // 101's ramp, 10 / 44 s of 255
    EXPECT_EQ(universes[0].slots[1], 153);  // 102 at the show's look
    EXPECT_EQ(universes[0].slots[9], 42);
    EXPECT_EQ(universes[1].slots[4], 9);
    EXPECT_EQ(universes[1].slots[0], 0);  // an added universe holds only the extras' writes
}

// A start given ahead of now: frame 0 waits for it, and the duration runs from it.
TEST(DmxSender, StartsWhereAsked) {
    const auto input = test::start_input({.artnet = {{{0, 0, 0}, 1}}, .sacn = {}});
    ASSERT_TRUE(input);
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.0f, 0.6f, 1.0f});
    DmxDestination to;
    to.protocol = Protocol::artnet;
    to.port = input->artnet_port();
    MovedClock clock;
    const auto stats = DmxSender(rig, base, ramp(0.25), to)
                           .run(
                               clock.clock(), [] { return false; }, clock.start + 1s);
    ASSERT_TRUE(stats) << stats.error().message;
    EXPECT_EQ(stats->frames, 11u);
    EXPECT_EQ(clock.now - clock.start, 1s + std::chrono::nanoseconds(10 * 1'000'000'000L / 44));
}

// Sent from the address asked for: Art-Net tells sources apart by it.
TEST(DmxSender, SentFromTheSourceAddress) {
    const auto input = test::start_input({.artnet = {{{0, 0, 0}, 1}}, .sacn = {}});
    ASSERT_TRUE(input);
    const Rig rig = three_dimmers();
    const auto base = at_dimmer({0.0f, 0.6f, 1.0f});
    DmxDestination to;
    to.protocol = Protocol::artnet;
    to.port = input->artnet_port();
    to.source = "127.0.0.2";
    MovedClock clock;
    const auto stats = DmxSender(rig, base, ramp(0.1), to).run(clock.clock(), [] { return false; });
    ASSERT_TRUE(stats) << stats.error().message;
    ASSERT_TRUE(wait_for([&] { return input->stats().applied == stats->frames; }));
    ASSERT_EQ(input->sources().size(), 1u);
    EXPECT_TRUE(input->sources()[0].address.starts_with("127.0.0.2:")) << input->sources()[0].address;

    to.source = "localhost";
    const auto refused = DmxSender(rig, base, ramp(0.1), to).run(clock.clock(), [] { return false; });
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().message, "source \"localhost\" is not an IPv4 address");
}

}  // namespace
}  // namespace previs::control
