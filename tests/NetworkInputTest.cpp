// NetInput over loopback on ephemeral ports: Art-Net and sACN datagrams sent to it reach their
// universes, an ArtPoll is answered, sACN arrives by multicast (only for the groups it joined) and
// by unicast. No fixed sleeps: conditions are awaited with a deadline.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include "previs/control/net_input.hpp"
#include "net_input_support.hpp"

namespace previs::control {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;

bool wait_for(const std::function<bool()>& condition, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto deadline = Clock::now() + timeout;
    while (!condition()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::yield();
    }
    return true;
}

// A console's UDP socket on loopback; multicast goes out on loopback too.
struct Console {
    int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    Console() {
        in_addr loopback{htonl(INADDR_LOOPBACK)};
        ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
        timeval timeout{5, 0};
        ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    }
    ~Console() { ::close(fd); }
    void send(const Bytes& packet, std::uint32_t to, int port) const {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<std::uint16_t>(port));
        address.sin_addr.s_addr = htonl(to);
        ASSERT_EQ(::sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&address), sizeof address),
                  static_cast<ssize_t>(packet.size()));
    }
    Bytes receive() const {
        Bytes buffer(1500);
        const ssize_t n = ::recv(fd, buffer.data(), buffer.size(), 0);
        buffer.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        return buffer;
    }
};

Bytes sacn_to(int universe, std::uint8_t value, std::uint8_t sequence) {
    SacnData data;
    data.source_name = "loopback console";
    data.universe = universe;
    data.sequence = sequence;
    data.slots = {value, 0, 0};
    return sacn_packet(data);
}

TEST(NetInput, ArtDmxOverLoopbackReachesItsUniverse) {
    const auto input = test::start_input({.artnet = {{{0, 0, 1}, 2}}, .sacn = {}});
    ASSERT_TRUE(input);
    const Console console;
    console.send(art_dmx({0, 0, 1}, 1, Bytes{77, 78}), INADDR_LOOPBACK, input->artnet_port());
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[1].slots[0] == 77; }));
    EXPECT_EQ(input->snapshot()[1].slots[1], 78);
    EXPECT_NE(input->snapshot()[1].updated, Clock::time_point{});
    ASSERT_EQ(input->sources().size(), 1u);
    EXPECT_EQ(input->sources()[0].name, "Art-Net 127.0.0.1");
    EXPECT_EQ(input->sacn_port(), 0);  // sACN off: nothing mapped
    EXPECT_EQ(input->description(), "Art-Net on 127.0.0.1:" + std::to_string(input->artnet_port()) + " (0:0:1=2)");
}

TEST(NetInput, ArtPollAnsweredToThePollersAddressOnTheArtNetPort) {
    // Art-Net 4: the reply is unicast to the poller's address on the Art-Net port, whichever port
    // the poll came from. Here that port is another ephemeral socket's, the tests' 6454.
    const Console poller, artnet_port;
    sockaddr_in bound{};
    bound.sin_family = AF_INET;
    bound.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(artnet_port.fd, reinterpret_cast<sockaddr*>(&bound), sizeof bound), 0);
    socklen_t length = sizeof bound;
    ASSERT_EQ(::getsockname(artnet_port.fd, reinterpret_cast<sockaddr*>(&bound), &length), 0);
    NetInputOptions options;
    options.map.artnet = {{{0, 0, 1}, 1}};
    options.artnet_port = 0;
    options.artnet_reply_port = ntohs(bound.sin_port);
    const auto input = NetInput::start(options);
    ASSERT_TRUE(input) << input.error().message;
    poller.send(art_poll(), INADDR_LOOPBACK, (*input)->artnet_port());
    const Bytes reply = artnet_port.receive();
    ASSERT_EQ(reply.size(), kArtPollReplySize);
    EXPECT_EQ(reply[8], 0x00);
    EXPECT_EQ(reply[9], 0x21);  // OpPollReply
    EXPECT_EQ(Bytes(reply.begin() + 10, reply.begin() + 14), (Bytes{127, 0, 0, 1}));
    EXPECT_EQ(reply[190], 1);  // SwOut of port 1: universe 1
    EXPECT_EQ((*input)->stats().polls, 1u);
}

TEST(NetInput, SacnByMulticastForTheJoinedGroupsAndByUnicast) {
    const auto input = test::start_input({.artnet = {}, .sacn = {3}});
    ASSERT_TRUE(input);
    const Console console;
    // Universe 4's group was not joined: its packet never arrives (it would count as not mapped,
    // ahead of universe 3's, sent after it from the same socket).
    console.send(sacn_to(4, 44, 1), sacn_multicast_group(4), input->sacn_port());
    console.send(sacn_to(3, 33, 1), sacn_multicast_group(3), input->sacn_port());
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[2].slots[0] == 33; }));
    EXPECT_EQ(input->stats().datagrams, 1u);
    EXPECT_EQ(input->stats().not_mapped, 0u);
    console.send(sacn_to(3, 34, 2), INADDR_LOOPBACK, input->sacn_port());
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[2].slots[0] == 34; }));
    ASSERT_EQ(input->sources().size(), 1u);
    EXPECT_EQ(input->sources()[0].name, "loopback console");
    EXPECT_EQ(input->sources()[0].packets, 2u);
}

TEST(NetInput, SacnJoinsMoreGroupsThanOneSocketMay) {
    UniverseMap map;
    for (int u = 1; u <= 64; ++u) map.sacn.push_back(u);
    const auto input = test::start_input(map);
    ASSERT_TRUE(input);
    const Console console;
    for (const int u : {1, 20, 21, 64})
        console.send(sacn_to(u, static_cast<std::uint8_t>(u), 1), sacn_multicast_group(u), input->sacn_port());
    ASSERT_TRUE(wait_for([&] { return input->stats().applied == 4; }));
    EXPECT_EQ(input->snapshot()[20].slots[0], 21);
    EXPECT_EQ(input->snapshot()[63].slots[0], 64);
    EXPECT_EQ(input->description(), "sACN on 127.0.0.1:" + std::to_string(input->sacn_port()) + " (1-64)");
}

TEST(NetInput, AnInterfaceNoneHasIsRefused) {
    NetInputOptions options;
    options.interface = "10.9.9.9";
    options.map.sacn = {1};
    EXPECT_EQ(NetInput::start(options).error().message, "--dmx-interface: no interface has the address 10.9.9.9");
    options.interface = "localhost";
    EXPECT_EQ(NetInput::start(options).error().message, "--dmx-interface: \"localhost\" is not an IPv4 address");
}

TEST(NetInput, UniverseListsAreRanges) {
    EXPECT_EQ(universe_list_text({7, 1, 2, 3, 5}), "1-3, 5, 7");
    EXPECT_EQ(universe_list_text({4}), "4");
}

}  // namespace
}  // namespace previs::control
