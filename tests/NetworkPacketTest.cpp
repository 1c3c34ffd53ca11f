// Art-Net and sACN from literal packets, no sockets (as OLA's ArtNetNodeTest and E131InflatorTest
// feed literal bytes): the packets' fields, the refusals (counted, nothing applied), the E1.31
// merge of sources by priority, the 2.5 s timeout, stream termination, the sequence rule, preview
// data, and ArtSync. The clock is a value the tests move.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "previs/control/artnet.hpp"
#include "previs/control/dmx_receiver.hpp"
#include "previs/control/e131.hpp"
#include "previs/control/poll_reply_limit.hpp"
#include "previs/core/network_source.hpp"
#include "previs/control/source_merge.hpp"
#include "net_packets.hpp"

namespace previs::control {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
const Clock::time_point kT0 = Clock::time_point{} + 100s;
constexpr std::uint32_t kConsoleA = 0xC0A80064;  // 192.168.0.100
constexpr std::uint32_t kConsoleB = 0xC0A80065;
using test::kArtDmx;
using test::kArtPoll;
using test::kArtSync;
using test::kTargetedPollNet1;
using test::sacn_literal;

Bytes artdmx_to(PortAddress a, std::initializer_list<std::uint8_t> slots) {
    Bytes p = kArtDmx;
    p[14] = static_cast<std::uint8_t>(a.value() & 0xFF);
    p[15] = static_cast<std::uint8_t>(a.value() >> 8);
    p.resize(18);
    p[17] = static_cast<std::uint8_t>(slots.size());
    p.insert(p.end(), slots);
    return p;
}

TEST(ArtNet, ArtDmxFields) {
    const auto packet = parse_artnet(kArtDmx);
    ASSERT_TRUE(packet) << packet.error().message;
    const ArtDmx& dmx = std::get<ArtDmx>(*packet);
    EXPECT_EQ(dmx.address, (PortAddress{1, 2, 1}));
    EXPECT_EQ(dmx.address.value(), 0x121);
    EXPECT_EQ(dmx.sequence, 5);
    EXPECT_EQ(dmx.data, (Bytes{10, 20, 30, 40}));
    EXPECT_EQ(art_dmx({1, 2, 1}, 5, Bytes{10, 20, 30, 40}), kArtDmx);  // the console's builder
}

TEST(ArtNet, OddSlotCountsArePaddedToEven) {
    const Bytes p = art_dmx({0, 0, 0}, 0, Bytes{7, 8, 9});
    ASSERT_EQ(p.size(), 22u);
    EXPECT_EQ(p[17], 4);
    EXPECT_EQ(p[21], 0);
}

TEST(ArtNet, MalformedPacketsRefused) {
    Bytes odd = kArtDmx;
    odd[17] = 3;
    Bytes long_one = kArtDmx;
    long_one[16] = 0x02;
    long_one[17] = 0x02;
    const Bytes truncated(kArtDmx.begin(), kArtDmx.end() - 1);
    Bytes not_artnet = kArtDmx;
    not_artnet[0] = 'a';
    const Bytes short_poll(kArtPoll.begin(), kArtPoll.begin() + 12);
    EXPECT_EQ(parse_artnet(odd).error().message, "ArtDmx: length 3 is not 2..512 and even");
    EXPECT_EQ(parse_artnet(long_one).error().message, "ArtDmx: length 514 is not 2..512 and even");
    EXPECT_EQ(parse_artnet(truncated).error().message, "ArtDmx: truncated (21 of 22 bytes)");
    EXPECT_EQ(parse_artnet(not_artnet).error().message, "not Art-Net (no \"Art-Net\" header)");
    EXPECT_EQ(parse_artnet(short_poll).error().message, "ArtPoll: truncated (12 of 14 bytes)");

    DmxReceiver receiver({.artnet = {{{1, 2, 1}, 1}}}, {127, 0, 0, 1});
    for (const Bytes& p : {odd, long_one, truncated, not_artnet, short_poll})
        receiver.receive(Protocol::artnet, p, kConsoleA, 6454, kT0);
    EXPECT_EQ(receiver.stats().malformed, 5u);
    EXPECT_EQ(receiver.stats().applied, 0u);
    EXPECT_EQ(receiver.stats().last_refusal, "192.168.0.100:6454: ArtPoll: truncated (12 of 14 bytes)");
    EXPECT_EQ(receiver.universes()[0].updated, Clock::time_point{});
    EXPECT_TRUE(receiver.sources().empty());
}

TEST(ArtNet, OtherOpCodesAreIgnoredNotRefused) {
    const Bytes reply = art_poll_reply({});  // another node answering a poll on the network
    const auto packet = parse_artnet(reply);
    ASSERT_TRUE(packet);
    EXPECT_EQ(std::get<ArtOther>(*packet).opcode, 0x2100);
    DmxReceiver receiver({.artnet = {{{0, 0, 0}, 1}}}, {127, 0, 0, 1});
    EXPECT_TRUE(receiver.receive(Protocol::artnet, reply, kConsoleA, 6454, kT0).empty());
    EXPECT_EQ(receiver.stats().malformed, 0u);
    EXPECT_EQ(receiver.stats().applied, 0u);
}

TEST(ArtNet, ArtDmxOfAMappedPortReachesItsUniverse) {
    DmxReceiver receiver({.artnet = {{{1, 2, 1}, 3}}}, {127, 0, 0, 1});
    receiver.receive(Protocol::artnet, kArtDmx, kConsoleA, 6454, kT0);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {1, 2}), kConsoleA, 6454, kT0);  // not mapped
    ASSERT_EQ(receiver.universes().size(), 3u);
    const Universe& u = receiver.universes()[2];
    EXPECT_EQ(u.updated, kT0);
    EXPECT_EQ(u.slots[0], 10);
    EXPECT_EQ(u.slots[3], 40);
    EXPECT_EQ(u.slots[4], 0);
    EXPECT_EQ(receiver.universes()[0].updated, Clock::time_point{});
    EXPECT_EQ(receiver.stats().applied, 1u);
    EXPECT_EQ(receiver.stats().not_mapped, 1u);
    ASSERT_EQ(receiver.sources().size(), 1u);
    const SourceInfo s = receiver.sources()[0];
    EXPECT_EQ(s.name, "Art-Net 192.168.0.100");
    EXPECT_EQ(s.address, "192.168.0.100:6454");
    EXPECT_EQ(s.universe, 3);
    EXPECT_EQ(s.priority, 100);
    EXPECT_EQ(s.last, kT0);
}

TEST(ArtNet, ArtPollAnsweredWithOneReplyPerNetAndSubNet) {
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}, {{0, 0, 2}, 2}, {{1, 3, 0}, 5}}}, {127, 0, 0, 1}, "previs");
    const auto replies = receiver.receive(Protocol::artnet, kArtPoll, kConsoleA, 6454, kT0);
    ASSERT_EQ(replies.size(), 2u);
    const Bytes& r = replies[0];
    ASSERT_EQ(r.size(), 239u);
    EXPECT_EQ(Bytes(r.begin(), r.begin() + 10), (Bytes{'A', 'r', 't', '-', 'N', 'e', 't', 0, 0x00, 0x21}));
    EXPECT_EQ(Bytes(r.begin() + 10, r.begin() + 16), (Bytes{127, 0, 0, 1, 0x36, 0x19}));  // IP, port 6454 LE
    EXPECT_EQ(r[18], 0);                                                                  // NetSwitch
    EXPECT_EQ(r[19], 0);                                                                  // SubSwitch
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(&r[26])), "previs");
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(&r[108])), "#0001 [1] previs listening");
    EXPECT_EQ(r[172], 0);
    EXPECT_EQ(r[173], 2);                                                           // NumPorts
    EXPECT_EQ(Bytes(r.begin() + 174, r.begin() + 178), (Bytes{0x80, 0x80, 0, 0}));  // outputs of DMX512
    EXPECT_EQ(Bytes(r.begin() + 190, r.begin() + 194), (Bytes{1, 2, 0, 0}));        // SwOut
    EXPECT_EQ(r[211], 1);                                                           // BindIndex
    EXPECT_EQ(r[212], 0x08);                                                        // Status2: 15-bit port-addresses
    EXPECT_EQ(replies[1][18], 1);
    EXPECT_EQ(replies[1][19], 3);
    EXPECT_EQ(replies[1][173], 1);
    EXPECT_EQ(replies[1][190], 0);
    EXPECT_EQ(replies[1][211], 2);
    EXPECT_EQ(receiver.stats().polls, 1u);
}

Bytes targeted_poll(std::uint16_t bottom, std::uint16_t top) {
    Bytes p = kTargetedPollNet1;
    p[14] = static_cast<std::uint8_t>(top >> 8);
    p[15] = static_cast<std::uint8_t>(top & 0xFF);
    p[16] = static_cast<std::uint8_t>(bottom >> 8);
    p[17] = static_cast<std::uint8_t>(bottom & 0xFF);
    return p;
}

TEST(ArtNet, TargetedArtPollAnsweredOnlyForThePortsInItsRange) {
    const auto parsed = parse_artnet(kTargetedPollNet1);
    ASSERT_TRUE(parsed);
    EXPECT_EQ(std::get<ArtPoll>(*parsed).target, (PortAddressRange{0x0100, 0x01FF}));
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}, {{0, 0, 2}, 2}, {{1, 3, 0}, 5}}}, {127, 0, 0, 1});
    // Net 1 only: the one reply of net 1, sub-net 3.
    auto replies = receiver.receive(Protocol::artnet, kTargetedPollNet1, kConsoleA, 6454, kT0);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0][18], 1);  // NetSwitch
    EXPECT_EQ(replies[0][19], 3);  // SubSwitch
    EXPECT_EQ(replies[0][173], 1);
    // Port-address 0:0:2 alone: the reply of sub-net 0 with that one port.
    replies = receiver.receive(Protocol::artnet, targeted_poll(0x0002, 0x0002), kConsoleB, 6454, kT0);
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0][173], 1);  // NumPorts
    EXPECT_EQ(replies[0][190], 2);  // SwOut
    EXPECT_EQ(replies[0][211], 1);  // BindIndex
    EXPECT_EQ(receiver.stats().polls, 2u);
    // None of previs's ports in range (and a range that ends before it starts): no reply.
    EXPECT_TRUE(receiver.receive(Protocol::artnet, targeted_poll(0x0200, 0x7FFF), kConsoleA + 2, 6454, kT0).empty());
    EXPECT_TRUE(receiver.receive(Protocol::artnet, targeted_poll(0x0002, 0x0001), kConsoleA + 3, 6454, kT0).empty());
    EXPECT_EQ(receiver.stats().polls_for_others, 2u);
    EXPECT_EQ(receiver.stats().polls, 2u);
    // A 14-byte (pre-Art-Net 4) ArtPoll has no target fields: untargeted, whatever its flags.
    Bytes short_targeted = kArtPoll;
    short_targeted[12] = 0x20;
    EXPECT_FALSE(std::get<ArtPoll>(*parse_artnet(short_targeted)).target);
    EXPECT_EQ(receiver.receive(Protocol::artnet, short_targeted, kConsoleA + 4, 6454, kT0).size(), 2u);
    // Flags bit 5 clear: the target fields are not read.
    Bytes untargeted = targeted_poll(0x0200, 0x7FFF);
    untargeted[12] = 0x00;
    EXPECT_EQ(receiver.receive(Protocol::artnet, untargeted, kConsoleA + 5, 6454, kT0).size(), 2u);
}

TEST(PollReplyLimit, APollerGetsOneBurstASecondAndThreeAtOnce) {
    PollReplyLimiter limiter;
    EXPECT_TRUE(limiter.allow(kConsoleA, kT0));
    EXPECT_TRUE(limiter.allow(kConsoleA, kT0));
    EXPECT_TRUE(limiter.allow(kConsoleA, kT0 + 1ms));
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0 + 2ms));
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0 + 999ms));
    EXPECT_TRUE(limiter.allow(kConsoleB, kT0 + 999ms));  // another poller has its own
    EXPECT_TRUE(limiter.allow(kConsoleA, kT0 + 1001ms));
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0 + 1002ms));
    // A console polling every 2.5 s (Art-Net 4 wants the reply within 3 s) is always answered.
    for (int i = 1; i <= 24; ++i) EXPECT_TRUE(limiter.allow(kConsoleB, kT0 + 999ms + i * 2500ms)) << i;
}

TEST(PollReplyLimit, AllPollersTogetherGetThirtyTwoBurstsASecond) {
    PollReplyLimiter limiter;
    int answered = 0;
    for (std::uint32_t i = 0; i < 100; ++i) answered += limiter.allow(kConsoleA + i, kT0);
    EXPECT_EQ(answered, 32);
    EXPECT_FALSE(limiter.allow(kConsoleA + 200, kT0 + 31ms));
    EXPECT_TRUE(limiter.allow(kConsoleA + 200, kT0 + 31250us));  // 1/32 s later, one more
    EXPECT_FALSE(limiter.allow(kConsoleA + 201, kT0 + 31250us));
    EXPECT_EQ(limiter.peers(), 33u);  // a poll past the total is not remembered
}

TEST(PollReplyLimit, PollersRememberedAreBounded) {
    PollReplyLimiter limiter({.peers = 4});
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(limiter.allow(kConsoleA, kT0));
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0));
    for (std::uint32_t i = 1; i <= 3; ++i) EXPECT_TRUE(limiter.allow(kConsoleA + i, kT0 + i * 1ms));
    EXPECT_EQ(limiter.peers(), 4u);
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0 + 4ms));     // heard again: the latest now
    EXPECT_TRUE(limiter.allow(kConsoleA + 4, kT0 + 5ms));  // a fifth forgets A + 1, heard least lately
    EXPECT_EQ(limiter.peers(), 4u);
    EXPECT_FALSE(limiter.allow(kConsoleA, kT0 + 6ms));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(limiter.allow(kConsoleA + 1, kT0 + 7ms));  // forgotten: afresh
}

TEST(ArtNet, APollFloodIsAnsweredWithinTheRateLimit) {
    // 16 sub-nets mapped: 16 replies a poll, 239 bytes each, to a 14-byte poll.
    UniverseMap map;
    for (int sub = 0; sub < 16; ++sub) map.artnet.push_back({{0, sub, 0}, sub + 1});
    DmxReceiver receiver(map, {127, 0, 0, 1});
    std::size_t replies = 0;
    for (int i = 0; i < 5000; ++i)  // 5,000 polls in a second from one address
        replies += receiver.receive(Protocol::artnet, kArtPoll, kConsoleA, 6454, kT0 + i * 200us).size();
    EXPECT_EQ(replies, 3u * 16u);
    EXPECT_EQ(receiver.stats().polls, 3u);
    EXPECT_EQ(receiver.stats().poll_replies_dropped, 4997u);
    // From ever new (spoofed) addresses: 32 polls a second answered in all.
    for (std::uint32_t i = 0; i < 5000; ++i)
        replies += receiver.receive(Protocol::artnet, kArtPoll, kConsoleB + i, 6454, kT0 + 10s + i * 200us).size();
    EXPECT_EQ(receiver.stats().polls, 3u + 32u + 31u);  // the burst, then one each 1/32 s
    EXPECT_EQ(replies, receiver.stats().polls * 16u);
    EXPECT_EQ(receiver.stats().poll_replies_dropped, 4997u + 5000u - 63u);
    // The console polling as usual is answered again.
    EXPECT_EQ(receiver.receive(Protocol::artnet, kArtPoll, kConsoleA, 6454, kT0 + 20s).size(), 16u);
}

TEST(ArtNet, ArtSyncAppliesHeldFramesTogether) {
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}, {{0, 0, 2}, 2}}}, {127, 0, 0, 1});
    receiver.receive(Protocol::artnet, kArtSync, kConsoleA, 6454, kT0);  // the console syncs from now on
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {11, 12}), kConsoleA, 6454, kT0 + 1ms);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 2}, {21, 22}), kConsoleA, 6454, kT0 + 2ms);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 2}, {23, 24}), kConsoleA, 6454, kT0 + 3ms);
    EXPECT_EQ(receiver.universes()[0].updated, Clock::time_point{});  // held
    EXPECT_EQ(receiver.universes()[1].updated, Clock::time_point{});
    receiver.receive(Protocol::artnet, kArtSync, kConsoleA, 6454, kT0 + 20ms);
    EXPECT_EQ(receiver.universes()[0].updated, kT0 + 20ms);  // both at the sync
    EXPECT_EQ(receiver.universes()[1].updated, kT0 + 20ms);
    EXPECT_EQ(receiver.universes()[0].slots[0], 11);
    EXPECT_EQ(receiver.universes()[1].slots[0], 23);  // the latest frame before the sync
    EXPECT_EQ(receiver.stats().syncs, 2u);
    // Another console's ArtSync does not release this one's frames.
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {31, 32}), kConsoleA, 6454, kT0 + 30ms);
    receiver.receive(Protocol::artnet, kArtSync, kConsoleB, 6454, kT0 + 31ms);
    EXPECT_EQ(receiver.universes()[0].slots[0], 11);
    // No ArtSync for 4 s: the console is asynchronous again and what it held goes out.
    receiver.expire(kT0 + 20ms + kArtSyncHold);
    EXPECT_EQ(receiver.universes()[0].slots[0], 31);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {41, 42}), kConsoleA, 6454, kT0 + 5s);
    EXPECT_EQ(receiver.universes()[0].slots[0], 41);
}

TEST(ArtNet, FramesHeldForSyncAreBoundedAndTheOneHeldLongestMakesRoom) {
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}}}, {127, 0, 0, 1});
    for (std::uint32_t i = 0; i <= kMaxSourcesPerUniverse; ++i) {
        const auto t = kT0 + i * 1ms;
        receiver.receive(Protocol::artnet, kArtSync, kConsoleA + i, 6454, t);
        receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {static_cast<std::uint8_t>(i), 2}), kConsoleA + i, 6454,
                         t);
    }
    EXPECT_EQ(receiver.stats().sources_evicted, 1u);  // one port: as many held as it could merge
    EXPECT_EQ(receiver.stats().sources_refused, 0u);
    EXPECT_EQ(receiver.stats().applied, 0u);
    receiver.receive(Protocol::artnet, kArtSync, kConsoleA, 6454, kT0 + 20ms);  // its frame made room
    EXPECT_EQ(receiver.stats().applied, 0u);
    receiver.receive(Protocol::artnet, kArtSync, kConsoleA + 16, 6454, kT0 + 21ms);  // the newcomer's is held
    EXPECT_EQ(receiver.stats().applied, 1u);
    EXPECT_EQ(receiver.universes()[0].slots[0], 16);
}

TEST(ArtNet, SendersHoldingForSyncAreBounded) {
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}}}, {127, 0, 0, 1});
    receiver.receive(Protocol::artnet, kArtSync, kConsoleA, 6454, kT0);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {7, 7}), kConsoleA, 6454, kT0);
    EXPECT_EQ(receiver.stats().applied, 0u);  // held for the next ArtSync
    // As many more senders of ArtSync as are tracked (spoofed addresses, say): the first to have
    // synced is asynchronous again, and what it held goes out.
    for (std::uint32_t i = 1; i < kMaxSyncedSenders; ++i)
        receiver.receive(Protocol::artnet, kArtSync, kConsoleB + i, 6454, kT0 + 1ms);
    EXPECT_EQ(receiver.stats().applied, 0u);
    receiver.receive(Protocol::artnet, kArtSync, kConsoleB + kMaxSyncedSenders, 6454, kT0 + 2ms);
    EXPECT_EQ(receiver.stats().applied, 1u);
    EXPECT_EQ(receiver.universes()[0].slots[0], 7);
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {8, 8}), kConsoleA, 6454, kT0 + 3ms);
    EXPECT_EQ(receiver.universes()[0].slots[0], 8);  // not held any more
}

TEST(ArtNet, AFullSourceTableNeverLocksOutANewcomer) {
    // Art-Net has no priority: a newcomer to a full table takes the place of the source silent
    // longest. 16 senders, each every 0.5 s (one every 31.25 ms), fill the port; a console at 44 Hz
    // gets in and, never the one silent longest, stays.
    DmxReceiver receiver({.artnet = {{{0, 0, 1}, 1}}}, {127, 0, 0, 1});
    int sender = 0;
    auto next_sender = kT0;
    const auto senders_until = [&](Clock::time_point t) {
        for (; next_sender <= t; next_sender += 31250us, sender = (sender + 1) % 16)
            receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {0, 0}), kConsoleB + sender, 6454, next_sender);
    };
    senders_until(kT0 + 2s);
    ASSERT_EQ(receiver.sources().size(), kMaxSourcesPerUniverse);
    for (auto t = kT0 + 2s; t < kT0 + 4s; t += 23ms) {
        senders_until(t);
        receiver.receive(Protocol::artnet, artdmx_to({0, 0, 1}, {200, 100}), kConsoleA, 6454, t);
        EXPECT_EQ(receiver.universes()[0].slots[0], 200);
        EXPECT_EQ(receiver.sources().size(), kMaxSourcesPerUniverse);
    }
    EXPECT_EQ(receiver.stats().sources_refused, 0u);
    EXPECT_GE(receiver.stats().sources_evicted, 1u);
    const auto sources = receiver.sources();
    EXPECT_EQ(std::ranges::count_if(sources, [](const SourceInfo& s) { return s.name == "Art-Net 192.168.0.100"; }), 1);
}

Bytes sacn(std::uint8_t cid_last, int priority, std::uint8_t sequence, std::initializer_list<std::uint8_t> slots,
           std::uint8_t options = 0) {
    SacnData d;
    d.cid[15] = cid_last;
    d.source_name = "source " + std::to_string(cid_last);
    d.priority = priority;
    d.sequence = sequence;
    d.preview = options & 0x80;
    d.terminated = options & 0x40;
    d.universe = 7;
    d.slots = slots;
    return sacn_packet(d);
}

TEST(Sacn, RootFramingAndDmpLayers) {
    const Bytes p = sacn_literal();
    ASSERT_EQ(p.size(), 130u);
    const auto data = parse_sacn(p);
    ASSERT_TRUE(data) << data.error().message;
    EXPECT_EQ(cid_text(data->cid), "0102030405060708090a0b0c0d0e0f10");
    EXPECT_EQ(data->source_name, "Console A");
    EXPECT_EQ(data->priority, 100);
    EXPECT_EQ(data->sequence, 1);
    EXPECT_FALSE(data->preview);
    EXPECT_FALSE(data->terminated);
    EXPECT_EQ(data->universe, 7);
    EXPECT_EQ(data->start_code, 0);
    EXPECT_EQ(data->slots, (Bytes{10, 20, 30, 40}));
    EXPECT_EQ(sacn_packet(*data), p);  // the console's builder makes the same bytes
    EXPECT_EQ(sacn_multicast_group(7), 0xEFFF0007u);
    EXPECT_EQ(sacn_multicast_group(513), 0xEFFF0201u);  // 239.255.2.1
}

TEST(Sacn, MalformedPacketsRefusedAndNothingApplied) {
    const Bytes good = sacn_literal();
    auto with = [&](std::size_t at, std::uint8_t value) {
        Bytes p = good;
        p[at] = value;
        return p;
    };
    const Bytes truncated(good.begin(), good.end() - 1);
    EXPECT_EQ(parse_sacn(with(21, 0x08)).error().message, "root layer: extended packet (discovery or sync), not data");
    const std::vector<std::pair<Bytes, std::string>> cases{
        {with(4, 'X'), "root layer: not ACN (no \"ASC-E1.17\" preamble)"},
        {with(21, 0x09), "root layer: vector 0x00000009 is not E1.31 data (0x00000004)"},
        {truncated, "root layer: length 114 disagrees with the packet's 113 bytes"},
        {with(39, 0x5B), "framing layer: length 91 disagrees with the packet's 92 bytes"},
        {with(43, 0x01), "framing layer: vector 0x00000001 is not data (0x00000002)"},
        {with(108, 201), "framing layer: priority 201 is not 0..200"},
        {with(114, 0), "framing layer: universe 0 is not 1..63999"},
        {with(118, 0xA2), "DMP layer: not a set-property message from address 0 in steps of 1"},
        {with(124, 0x06), "DMP layer: property count 6 disagrees with the packet's 5 values (1..513)"},
        {Bytes(good.begin(), good.begin() + 30), "root layer: truncated (30 of 38 bytes)"},
    };
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    for (const auto& [packet, message] : cases) {
        const auto parsed = parse_sacn(packet);
        ASSERT_FALSE(parsed) << message;
        EXPECT_EQ(parsed.error().message, message);
        receiver.receive(Protocol::sacn, packet, kConsoleA, 5568, kT0);
    }
    EXPECT_EQ(receiver.stats().malformed, cases.size());
    EXPECT_EQ(receiver.stats().applied, 0u);
    EXPECT_EQ(receiver.universes()[6].updated, Clock::time_point{});
    EXPECT_TRUE(receiver.sources().empty());
}

TEST(Sacn, HighestPriorityWinsTheWholeUniverse) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    receiver.receive(Protocol::sacn, sacn(1, 100, 1, {200, 200, 200}), kConsoleA, 5568, kT0);
    receiver.receive(Protocol::sacn, sacn(2, 150, 1, {50, 0}), kConsoleB, 5568, kT0 + 1ms);
    const Universe& u = receiver.universes()[6];
    EXPECT_EQ(u.slots[0], 50);
    EXPECT_EQ(u.slots[1], 0);
    EXPECT_EQ(u.slots[2], 0);  // past what the winner sent: not the loser's 200
    EXPECT_EQ(u.priority, 150);
    receiver.receive(Protocol::sacn, sacn(1, 100, 2, {255, 255, 255}), kConsoleA, 5568, kT0 + 2ms);
    EXPECT_EQ(u.slots[0], 50);  // the lower priority changes nothing
}

TEST(Sacn, EqualPrioritiesMergeHighestTakesPrecedence) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    receiver.receive(Protocol::sacn, sacn(1, 120, 1, {200, 10, 0}), kConsoleA, 5568, kT0);
    receiver.receive(Protocol::sacn, sacn(2, 120, 1, {100, 90}), kConsoleB, 5568, kT0 + 1ms);
    const Universe& u = receiver.universes()[6];
    EXPECT_EQ(u.slots[0], 200);
    EXPECT_EQ(u.slots[1], 90);
    EXPECT_EQ(u.slots[2], 0);
    ASSERT_EQ(receiver.sources().size(), 2u);
    EXPECT_EQ(receiver.sources()[0].name, "source 1");
    EXPECT_EQ(receiver.sources()[1].priority, 120);
}

TEST(Sacn, SilentSourceDroppedAfterTwoAndAHalfSeconds) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    receiver.receive(Protocol::sacn, sacn(2, 150, 1, {50}), kConsoleB, 5568, kT0);
    std::uint8_t sequence = 1;
    const auto lower_until = [&](Clock::time_point from, Clock::time_point to) {  // at 10 Hz
        for (auto t = from; t <= to; t += 100ms)
            receiver.receive(Protocol::sacn, sacn(1, 100, sequence++, {200}), kConsoleA, 5568, t);
    };
    lower_until(kT0, kT0 + 2400ms);
    receiver.expire(kT0 + 2499ms);
    EXPECT_EQ(receiver.universes()[6].slots[0], 50);
    EXPECT_EQ(receiver.stats().timed_out, 0u);
    receiver.expire(kT0 + 2500ms);
    EXPECT_EQ(receiver.stats().timed_out, 1u);
    EXPECT_EQ(receiver.universes()[6].slots[0], 200);  // the next priority takes over
    EXPECT_EQ(receiver.universes()[6].priority, 100);
    EXPECT_EQ(receiver.universes()[6].updated, kT0 + 2500ms);
    EXPECT_EQ(receiver.sources().size(), 1u);
    lower_until(kT0 + 2500ms, kT0 + 3s);
    // The last one silent too: the universe holds its values, silent since its last packet.
    receiver.expire(kT0 + 6s);
    EXPECT_EQ(receiver.universes()[6].slots[0], 200);
    EXPECT_EQ(receiver.universes()[6].updated, kT0 + 3s);
    EXPECT_TRUE(receiver.sources().empty());
    EXPECT_EQ(receiver.stats().timed_out, 2u);
}

TEST(Sacn, StreamTerminatedDropsTheSourceAtOnce) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    receiver.receive(Protocol::sacn, sacn(1, 100, 1, {200}), kConsoleA, 5568, kT0);
    receiver.receive(Protocol::sacn, sacn(2, 150, 1, {50}), kConsoleB, 5568, kT0);
    receiver.receive(Protocol::sacn, sacn(2, 150, 2, {0}, 0x40), kConsoleB, 5568, kT0 + 10ms);
    EXPECT_EQ(receiver.stats().terminated, 1u);
    EXPECT_EQ(receiver.universes()[6].slots[0], 200);  // the terminating packet's data is not applied
    EXPECT_EQ(receiver.universes()[6].updated, kT0 + 10ms);
    EXPECT_EQ(receiver.sources().size(), 1u);
}

TEST(Sacn, SequenceNumbersGoingBackAreDiscarded) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    const auto send = [&](std::uint8_t sequence, std::uint8_t value) {
        receiver.receive(Protocol::sacn, sacn(1, 100, sequence, {value}), kConsoleA, 5568, kT0);
        return receiver.universes()[6].slots[0];
    };
    EXPECT_EQ(send(10, 1), 1);
    EXPECT_EQ(send(9, 2), 1);   // late
    EXPECT_EQ(send(10, 3), 1);  // duplicated
    EXPECT_EQ(send(11, 4), 4);
    EXPECT_EQ(send(248, 5), 4);  // 19 behind (11 - 248 mod 256): late
    EXPECT_EQ(send(247, 6), 6);  // 20 behind: the source restarted
    EXPECT_EQ(send(3, 7), 7);    // forward across the wrap
    EXPECT_EQ(receiver.stats().out_of_sequence, 3u);
    EXPECT_EQ(receiver.stats().applied, 4u);
}

TEST(Sacn, PreviewDataOtherStartCodesSyncAndUnlistenedUniversesIgnored) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    Bytes sync = sacn_literal();
    sync[21] = 0x08;  // the root's extended vector: a synchronisation or discovery packet
    receiver.receive(Protocol::sacn, sync, kConsoleA, 5568, kT0);
    receiver.receive(Protocol::sacn, sacn(1, 100, 1, {99}, 0x80), kConsoleA, 5568, kT0);
    Bytes text = sacn(1, 100, 2, {99});
    text[125] = 0x17;  // the text start code
    receiver.receive(Protocol::sacn, text, kConsoleA, 5568, kT0);
    SacnData other;
    other.universe = 8;
    other.slots = {1};
    receiver.receive(Protocol::sacn, sacn_packet(other), kConsoleA, 5568, kT0);
    EXPECT_EQ(receiver.stats().preview, 1u);
    EXPECT_EQ(receiver.stats().other_start_code, 1u);
    EXPECT_EQ(receiver.stats().not_mapped, 1u);
    EXPECT_EQ(receiver.stats().extended, 1u);
    EXPECT_EQ(receiver.stats().malformed, 0u);
    EXPECT_EQ(receiver.stats().applied, 0u);
    EXPECT_EQ(receiver.universes()[6].updated, Clock::time_point{});
}

TEST(Sacn, ArtNetAndSacnOnOneUniverseMergeAsOne) {
    DmxReceiver receiver({.artnet = {{{0, 0, 0}, 7}}, .sacn = {7}}, {127, 0, 0, 1});
    receiver.receive(Protocol::artnet, artdmx_to({0, 0, 0}, {30, 200}), kConsoleA, 6454, kT0);
    receiver.receive(Protocol::sacn, sacn(1, 100, 1, {100, 0}), kConsoleB, 5568, kT0);
    EXPECT_EQ(receiver.universes()[6].slots[0], 100);  // Art-Net counts as priority 100: HTP
    EXPECT_EQ(receiver.universes()[6].slots[1], 200);
    receiver.receive(Protocol::sacn, sacn(1, 101, 2, {100, 0}), kConsoleB, 5568, kT0);
    EXPECT_EQ(receiver.universes()[6].slots[1], 0);
}

TEST(Sacn, SourcesPerUniverseAreBounded) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    for (int i = 0; i <= static_cast<int>(kMaxSourcesPerUniverse); ++i)
        receiver.receive(Protocol::sacn, sacn(static_cast<std::uint8_t>(i), 100, 1, {1}), kConsoleA, 5568,
                         kT0 + i * 1ms);
    ASSERT_EQ(receiver.sources().size(), kMaxSourcesPerUniverse);
    EXPECT_EQ(receiver.stats().sources_evicted, 1u);  // equal priorities: the one silent longest made room
    EXPECT_EQ(receiver.sources()[0].name, "source 1");
    EXPECT_EQ(receiver.sources()[15].name, "source 16");
}

TEST(Sacn, TwentyPriorityZeroSourcesDoNotLockOutAConsole) {
    // 20 sources at priority 0 sending zeros every 0.5 s, the I/O thread expiring every 100 ms.
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    std::uint8_t flood_sequence = 0, console_sequence = 0;
    for (auto t = kT0; t < kT0 + 10s; t += 100ms) {
        if ((t - kT0) % 500ms == 0ms) {
            ++flood_sequence;
            for (std::uint8_t i = 0; i < 20; ++i)
                receiver.receive(Protocol::sacn, sacn(i, 0, flood_sequence, {0, 0}), kConsoleB, 5568, t + i * 1ms);
        }
        if (t >= kT0 + 5s)  // a console at priority 200
            receiver.receive(Protocol::sacn, sacn(100, 200, ++console_sequence, {255, 128}), kConsoleA, 5568, t + 50ms);
        receiver.expire(t + 99ms);
        if (t < kT0 + 5s) continue;
        EXPECT_EQ(receiver.universes()[6].slots[0], 255);
        EXPECT_EQ(receiver.universes()[6].priority, 200);
    }
    EXPECT_EQ(receiver.stats().applied, 20u * 20u + 50u - receiver.stats().sources_refused);
    EXPECT_EQ(receiver.sources().size(), kMaxSourcesPerUniverse);
}

TEST(Sacn, AFullTableMakesRoomFromTheLowestPriorityThenTheLongestSilent) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    for (std::uint8_t i = 0; i < kMaxSourcesPerUniverse; ++i)
        receiver.receive(Protocol::sacn, sacn(i, i == 3 || i == 9 ? 50 : 100, 1, {1}), kConsoleA, 5568, kT0 + i * 1ms);
    receiver.receive(Protocol::sacn, sacn(3, 50, 2, {1}), kConsoleA, 5568, kT0 + 20ms);  // 3 heard after 9
    const auto names = [&] {
        std::vector<std::string> all;
        for (const SourceInfo& s : receiver.sources()) all.push_back(s.name);
        return all;
    };
    const auto holds = [&](const std::string& name) { return std::ranges::count(names(), name) == 1; };
    receiver.receive(Protocol::sacn, sacn(16, 120, 1, {1}), kConsoleB, 5568, kT0 + 30ms);
    EXPECT_FALSE(holds("source 9"));  // priority 50, silent longest of the two
    EXPECT_TRUE(holds("source 3"));
    EXPECT_TRUE(holds("source 16"));
    receiver.receive(Protocol::sacn, sacn(17, 100, 1, {1}), kConsoleB, 5568, kT0 + 31ms);
    EXPECT_FALSE(holds("source 3"));
    receiver.receive(Protocol::sacn, sacn(18, 100, 1, {1}), kConsoleB, 5568, kT0 + 32ms);
    EXPECT_FALSE(holds("source 0"));  // all at 100 or more now: the one at 100 silent longest
    EXPECT_TRUE(holds("source 1"));
    EXPECT_EQ(receiver.stats().sources_evicted, 3u);
    EXPECT_EQ(receiver.stats().sources_refused, 0u);
    EXPECT_EQ(names().size(), kMaxSourcesPerUniverse);
}

TEST(Sacn, ALowerPriorityNeverTakesASlotFromAHigherOne) {
    DmxReceiver receiver({.sacn = {7}}, {127, 0, 0, 1});
    for (std::uint8_t i = 0; i < kMaxSourcesPerUniverse; ++i)
        receiver.receive(Protocol::sacn, sacn(i, 1, 1, {1}), kConsoleA, 5568, kT0 + i * 1ms);
    receiver.receive(Protocol::sacn, sacn(50, 0, 1, {99}), kConsoleB, 5568, kT0 + 1s);
    EXPECT_EQ(receiver.stats().sources_refused, 1u);  // priority 0 against a table at priority 1
    EXPECT_EQ(receiver.stats().sources_evicted, 0u);
    EXPECT_EQ(receiver.universes()[6].slots[0], 1);
    EXPECT_EQ(receiver.sources()[0].name, "source 0");
    // Past their timeout, silent sources make room first, whatever their priority.
    receiver.receive(Protocol::sacn, sacn(50, 0, 2, {99}), kConsoleB, 5568, kT0 + 1ms + kSacnSourceTimeout);
    EXPECT_EQ(receiver.stats().timed_out, 2u);  // sources 0 and 1
    EXPECT_EQ(receiver.stats().sources_evicted, 0u);
    EXPECT_EQ(receiver.universes()[6].slots[0], 1);  // the rest, still at 1, win the merge
}

TEST(SourceMerge, PureFunctionOfFramesAndTime) {
    SourceFrame low, high, old;
    low.slots[0] = 200;
    low.priority = 50;
    low.received = kT0;
    high.slots[0] = 10;
    high.priority = 60;
    high.received = kT0 - 1s;
    old.slots[0] = 255;
    old.priority = 200;
    old.received = kT0 - 3s;  // past 2.5 s
    const std::vector<SourceFrame> frames{low, high, old};
    const auto merged = merge_sources(frames, kT0);
    ASSERT_TRUE(merged);
    EXPECT_EQ(merged->slots[0], 10);
    EXPECT_EQ(merged->priority, 60);
    EXPECT_EQ(merged->contributors, 1);
    EXPECT_EQ(merge_sources(frames, kT0 + 2s)->slots[0], 200);  // high silent for 3 s by then
    EXPECT_FALSE(merge_sources(frames, kT0 + 3s));
}

TEST(UniverseOptions, ArtNetPortsAndSacnRanges) {
    EXPECT_EQ(*parse_artnet_port("0:0:1=2"), (ArtNetPort{{0, 0, 1}, 2}));
    EXPECT_EQ(*parse_artnet_port("127:15:15=128"), (ArtNetPort{{127, 15, 15}, 128}));
    EXPECT_EQ(parse_artnet_port("0:16:1=2").error().message, "--artnet: \"0:16:1=2\": sub-net 16 is not 0..15");
    EXPECT_EQ(parse_artnet_port("128:0:1=2").error().message, "--artnet: \"128:0:1=2\": net 128 is not 0..127");
    EXPECT_EQ(parse_artnet_port("0:0:16=2").error().message, "--artnet: \"0:0:16=2\": universe 16 is not 0..15");
    EXPECT_EQ(parse_artnet_port("0:0:1=0").error().message, "--artnet: \"0:0:1=0\": previs universe 0 is not 1..128");
    EXPECT_EQ(parse_artnet_port("0:1=2").error().message, "--artnet: \"0:1=2\": expected NET:SUB:UNI=U, e.g. 0:0:1=1");
    EXPECT_EQ(*parse_sacn_universes("3"), (std::vector<int>{3}));
    EXPECT_EQ(*parse_sacn_universes("2-4"), (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(parse_sacn_universes("0").error().message, "--sacn: \"0\": universe 0 is not 1..128");
    EXPECT_EQ(parse_sacn_universes("4-2").error().message, "--sacn: \"4-2\": the range ends before it starts");
    EXPECT_EQ(parse_sacn_universes("x").error().message, "--sacn: \"x\": expected U or U-V, e.g. 1 or 1-4");
}

TEST(LatestUniverses, TheLaterWriteOfEachUniverseWins) {
    std::vector<Universe> modbus(2), artnet(3);
    modbus[0].slots[0] = 1;
    modbus[0].updated = kT0 + 1s;
    artnet[0].slots[0] = 2;
    artnet[0].updated = kT0;
    modbus[1].slots[0] = 3;
    modbus[1].updated = kT0;
    artnet[1].slots[0] = 4;
    artnet[1].updated = kT0 + 2s;
    artnet[2].slots[0] = 5;
    const std::vector<Universe> latest = latest_universes(modbus, artnet);
    ASSERT_EQ(latest.size(), 3u);
    EXPECT_EQ(latest[0].slots[0], 1);
    EXPECT_EQ(latest[1].slots[0], 4);
    EXPECT_EQ(latest[2].slots[0], 5);
    EXPECT_EQ(latest_universes(artnet, modbus)[1].updated, kT0 + 2s);
    EXPECT_TRUE(latest_universes({}, {}).empty());
}

}  // namespace
}  // namespace previs::control
