// previs::control: the Modbus register map fed from literal byte arrays (as OLA's ArtNetNodeTest
// feeds a literal packet), then the server over loopback on an ephemeral port with libmodbus's
// own client. No fixed sleeps: conditions are awaited with a deadline.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

#include "previs/control/modbus_access.hpp"
#include "previs/control/modbus_client.hpp"
#include "previs/control/modbus_protocol.hpp"
#include "previs/control/modbus_server.hpp"

namespace previs::control {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;
const Clock::time_point kNow = Clock::time_point{} + std::chrono::seconds(42);

struct Fixture : ::testing::Test {
    std::vector<Universe> universes = std::vector<Universe>(2);
    Status status{.frames_rendered = 7,
                  .last_frame_us = 16000,
                  .clients = 3,
                  .requests = 70000,
                  .refused = 2,
                  .last_snapshot = 5,
                  .snapshots_coalesced = 9};
    Handled run(const Bytes& frame) { return handle(frame, universes, status, kNow); }
    void expect_unchanged() {
        for (const Universe& u : universes) {
            EXPECT_EQ(u.updated, Clock::time_point{});
            for (std::uint8_t s : u.slots) ASSERT_EQ(s, 0);
        }
    }
};
using Protocol = Fixture;

TEST_F(Protocol, WriteSingleRegisterEchoesAndStamps) {
    const Bytes request{0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x11, 0x06, 0x02, 0x01, 0x00, 0x80};
    const Handled h = run(request);
    EXPECT_FALSE(h.malformed);
    EXPECT_EQ(h.exception, Exception::none);
    EXPECT_EQ(h.reply, request);
    EXPECT_EQ(universes[1].slots[1], 0x80);  // register 513 = universe 2, slot 2
    EXPECT_EQ(universes[1].updated, kNow);
    EXPECT_EQ(universes[0].updated, Clock::time_point{});
}

TEST_F(Protocol, ReadHoldingRegisters) {
    universes[0].slots[0] = 0x80;
    universes[0].slots[1] = 0xFF;
    const Handled h = run({0x12, 0x34, 0x00, 0x00, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x03});
    EXPECT_EQ(h.reply,
              (Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x09, 0x01, 0x03, 0x06, 0x00, 0x80, 0x00, 0xFF, 0x00, 0x00}));
    EXPECT_FALSE(h.wrote);
}

TEST_F(Protocol, WriteMultipleRegisters) {
    const Handled h =
        run({0x00, 0x03, 0x00, 0x00, 0x00, 0x0B, 0x01, 0x10, 0x01, 0xFF, 0x00, 0x02, 0x04, 0x00, 0x0A, 0x00, 0x0B});
    EXPECT_EQ(h.reply, (Bytes{0x00, 0x03, 0x00, 0x00, 0x00, 0x06, 0x01, 0x10, 0x01, 0xFF, 0x00, 0x02}));
    EXPECT_EQ(universes[0].slots[511], 10);  // register 511 = universe 1, slot 512
    EXPECT_EQ(universes[1].slots[0], 11);    // and the next one universe 2, slot 1
    EXPECT_EQ(universes[0].updated, kNow);
    EXPECT_EQ(universes[1].updated, kNow);
}

TEST_F(Protocol, ReadWriteMultipleWritesFirst) {
    const Handled h = run({0x00, 0x04, 0x00, 0x00, 0x00, 0x0D, 0x01, 0x17, 0x00, 0x00, 0x00, 0x02, 0x00, 0x01, 0x00,
                           0x01, 0x02, 0x00, 0x05});
    EXPECT_EQ(h.reply, (Bytes{0x00, 0x04, 0x00, 0x00, 0x00, 0x07, 0x01, 0x17, 0x04, 0x00, 0x00, 0x00, 0x05}));
    EXPECT_EQ(universes[0].slots[1], 5);
}

TEST_F(Protocol, ReadInputRegistersIsTheStatus) {
    const Handled h = run({0x00, 0x05, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x07});
    EXPECT_EQ(h.reply, (Bytes{0x00, 0x05, 0x00, 0x00, 0x00, 0x11, 0x01, 0x04, 0x0E, 0x00, 0x07, 0x3E,
                              0x80, 0x00, 0x03, 0xFF, 0xFF, 0x00, 0x02, 0x00, 0x05, 0x00, 0x09}));  // 70000 clamped
    const Handled past = run({0x00, 0x05, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x06, 0x00, 0x02});
    EXPECT_EQ(past.reply, (Bytes{0x00, 0x05, 0x00, 0x00, 0x00, 0x03, 0x01, 0x84, 0x02}));
}

TEST_F(Protocol, CoilsArePresses) {
    const Bytes snapshot{0x00, 0x06, 0x00, 0x00, 0x00, 0x06, 0x01, 0x05, 0x00, 0x03, 0xFF, 0x00};
    const Handled h = run(snapshot);
    EXPECT_EQ(h.reply, snapshot);
    EXPECT_EQ(h.presses, (std::array<int, 4>{0, 0, 0, 1}));
    EXPECT_EQ(run({0x00, 0x06, 0x00, 0x00, 0x00, 0x06, 0x01, 0x05, 0x00, 0x03, 0x00, 0x00}).presses,
              (std::array<int, 4>{}));  // releasing the button is no press
    const Handled multiple = run({0x00, 0x07, 0x00, 0x00, 0x00, 0x08, 0x01, 0x0F, 0x00, 0x00, 0x00, 0x04, 0x01, 0x05});
    EXPECT_EQ(multiple.reply, (Bytes{0x00, 0x07, 0x00, 0x00, 0x00, 0x06, 0x01, 0x0F, 0x00, 0x00, 0x00, 0x04}));
    EXPECT_EQ(multiple.presses, (std::array<int, 4>{1, 0, 1, 0}));
    const Handled past = run({0x00, 0x08, 0x00, 0x00, 0x00, 0x06, 0x01, 0x05, 0x00, 0x04, 0xFF, 0x00});
    EXPECT_EQ(past.reply, (Bytes{0x00, 0x08, 0x00, 0x00, 0x00, 0x03, 0x01, 0x85, 0x02}));
    EXPECT_EQ(past.presses, (std::array<int, 4>{}));
    const Handled odd = run({0x00, 0x09, 0x00, 0x00, 0x00, 0x06, 0x01, 0x05, 0x00, 0x00, 0x12, 0x34});
    EXPECT_EQ(odd.exception, Exception::illegal_value);
}

TEST_F(Protocol, ValueAbove255IsIllegalValueAndChangesNothing) {
    const Handled single = run({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00, 0x00, 0x01, 0x00});
    EXPECT_EQ(single.reply, (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x03, 0x01, 0x86, 0x03}));
    // The second of three values is too big: not even the first is applied.
    const Handled multiple = run({0x00, 0x02, 0x00, 0x00, 0x00, 0x0D, 0x01, 0x10, 0x00, 0x00, 0x00, 0x03, 0x06, 0x00,
                                  0x01, 0x01, 0x00, 0x00, 0x02});
    EXPECT_EQ(multiple.reply, (Bytes{0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x01, 0x90, 0x03}));
    EXPECT_EQ(multiple.exception, Exception::illegal_value);
    const Handled rw = run({0x00, 0x03, 0x00, 0x00, 0x00, 0x0D, 0x01, 0x17, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00,
                            0x01, 0x02, 0x01, 0x00});
    EXPECT_EQ(rw.reply, (Bytes{0x00, 0x03, 0x00, 0x00, 0x00, 0x03, 0x01, 0x97, 0x03}));
    expect_unchanged();
}

TEST_F(Protocol, AddressPastTheUniversesIsIllegalAddressAndChangesNothing) {
    // Two universes: registers 0..1023. Writing 1023 and 1024 must not write 1023 either.
    const Handled multiple =
        run({0x00, 0x01, 0x00, 0x00, 0x00, 0x0B, 0x01, 0x10, 0x03, 0xFF, 0x00, 0x02, 0x04, 0x00, 0x01, 0x00, 0x02});
    EXPECT_EQ(multiple.reply, (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x03, 0x01, 0x90, 0x02}));
    const Handled single = run({0x00, 0x02, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x04, 0x00, 0x00, 0x01});
    EXPECT_EQ(single.reply, (Bytes{0x00, 0x02, 0x00, 0x00, 0x00, 0x03, 0x01, 0x86, 0x02}));
    const Handled read = run({0x00, 0x03, 0x00, 0x00, 0x00, 0x06, 0x01, 0x03, 0x03, 0xFF, 0x00, 0x02});
    EXPECT_EQ(read.reply, (Bytes{0x00, 0x03, 0x00, 0x00, 0x00, 0x03, 0x01, 0x83, 0x02}));
    // A read/write whose read part is out of range writes nothing.
    const Handled rw = run({0x00, 0x04, 0x00, 0x00, 0x00, 0x0D, 0x01, 0x17, 0x04, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00,
                            0x01, 0x02, 0x00, 0x07});
    EXPECT_EQ(rw.exception, Exception::illegal_address);
    expect_unchanged();
}

TEST_F(Protocol, UnknownFunctionIsIllegalFunction) {
    const Handled h = run({0x00, 0x01, 0x00, 0x00, 0x00, 0x02, 0x01, 0x2B});
    EXPECT_EQ(h.reply, (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x03, 0x01, 0xAB, 0x01}));
}

TEST_F(Protocol, UnitIdIsIgnoredAndEchoed) {
    const Handled h = run({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0xFF, 0x03, 0x00, 0x00, 0x00, 0x01});
    EXPECT_EQ(h.reply, (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x05, 0xFF, 0x03, 0x02, 0x00, 0x00}));
}

TEST_F(Protocol, MalformedFrames) {
    // Protocol id 1.
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x01, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x01}).malformed);
    // A length field that lies: 7 for a 6-byte read request, 5 for it, 0x100 for anything.
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x00, 0x00, 0x07, 0x01, 0x03, 0x00, 0x00, 0x00, 0x01, 0x00}).malformed);
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x00, 0x00, 0x05, 0x01, 0x03, 0x00, 0x00, 0x00}).malformed);
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x01, 0x00}).malformed);
    // A byte count that disagrees with the length.
    EXPECT_TRUE(
        run({0x00, 0x01, 0x00, 0x00, 0x00, 0x09, 0x01, 0x10, 0x00, 0x00, 0x00, 0x01, 0x04, 0x00, 0x01}).malformed);
    // Truncated: the header alone, and half a request.
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01}).malformed);
    EXPECT_TRUE(run({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00}).malformed);
    expect_unchanged();

    const Bytes huge{0x00, 0x01, 0x00, 0x00, 0x01, 0x00};
    EXPECT_EQ(scan_frame(huge).kind, FrameScan::malformed);
    const Bytes empty{0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x01};
    EXPECT_EQ(scan_frame(empty).kind, FrameScan::malformed);
    const Bytes half{0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06};
    EXPECT_EQ(scan_frame(half).kind, FrameScan::incomplete);
    const Bytes two{0x00, 0x01, 0x00, 0x00, 0x00, 0x02, 0x01, 0x2B, 0x00, 0x02};
    EXPECT_EQ(scan_frame(two).kind, FrameScan::complete);
    EXPECT_EQ(scan_frame(two).size, 8u);
}

// --- over loopback -------------------------------------------------------------------------

bool wait_for(const std::function<bool()>& condition, std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto deadline = Clock::now() + timeout;
    while (!condition()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::yield();
    }
    return true;
}

// A clock the test moves by hand; it must outlive the server reading it.
struct ManualClock {
    std::atomic<Clock::rep> ticks{kNow.time_since_epoch().count()};
    Clock::time_point now() const { return Clock::time_point(Clock::duration(ticks.load())); }
    void advance(Clock::duration by) { ticks += by.count(); }
};

ServerOptions test_options(int universes = 2) {
    ServerOptions options;
    options.port = 0;
    options.universes = universes;
    options.clock = [] { return kNow; };
    return options;
}

ServerOptions test_options(const ManualClock& clock) {
    ServerOptions options = test_options();
    options.clock = [&clock] { return clock.now(); };
    return options;
}

std::unique_ptr<Server> start_server(ServerOptions options) {
    auto server = Server::start(std::move(options));
    EXPECT_TRUE(server) << server.error().message;
    EXPECT_NE((*server)->port(), 0);
    return std::move(*server);
}

std::unique_ptr<Server> start_server(int universes = 2) { return start_server(test_options(universes)); }

Client connect(const Server& server, int timeout_ms = 2000) {
    auto client = Client::connect("127.0.0.1", server.port(), timeout_ms);
    EXPECT_TRUE(client) << client.error().message;
    return std::move(*client);
}

// A raw TCP connection, for frames libmodbus would never send.
struct RawSocket {
    int fd = -1;
    RawSocket() : fd(::socket(AF_INET, SOCK_STREAM, 0)) {}  // not connected yet
    explicit RawSocket(int port) : RawSocket() { connect(port); }
    RawSocket(const RawSocket&) = delete;
    RawSocket& operator=(const RawSocket&) = delete;
    void connect(int port) const {
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
        timeval tv{5, 0};
        ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    }
    ~RawSocket() { close(); }
    void close() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
    void send(const Bytes& bytes) const {
        ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size()));
    }
    Bytes receive(std::size_t n) const {  // n bytes, or fewer if the server closed
        Bytes out(n);
        std::size_t got = 0;
        while (got < n) {
            const ssize_t r = ::recv(fd, out.data() + got, n - got, 0);
            if (r <= 0) break;
            got += static_cast<std::size_t>(r);
        }
        out.resize(got);
        return out;
    }
    bool closed_by_peer() const {
        std::uint8_t byte;
        return ::recv(fd, &byte, 1, 0) == 0;
    }
    bool open_and_quiet() const {  // nothing to read, and not closed, right now
        std::uint8_t byte;
        return ::recv(fd, &byte, 1, MSG_DONTWAIT) < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
    }
};

// The lowest descriptor number free now: every one below it is in use.
int lowest_free_fd() {
    const int fd = ::open("/dev/null", O_RDONLY);
    ::close(fd);
    return fd;
}

// The soft RLIMIT_NOFILE lowered while it lives: no descriptor numbered `limit` or above can be
// made (those already open stay).
struct DescriptorLimit {
    rlimit saved{};
    explicit DescriptorLimit(int limit) {
        ::getrlimit(RLIMIT_NOFILE, &saved);
        rlimit lowered = saved;
        lowered.rlim_cur = static_cast<rlim_t>(limit);
        EXPECT_EQ(::setrlimit(RLIMIT_NOFILE, &lowered), 0);
    }
    ~DescriptorLimit() { ::setrlimit(RLIMIT_NOFILE, &saved); }
    DescriptorLimit(const DescriptorLimit&) = delete;
    DescriptorLimit& operator=(const DescriptorLimit&) = delete;
};

TEST(Server, AWriteChangesTheSnapshot) {
    auto server = start_server();
    Client client = connect(*server);
    ASSERT_TRUE(client.write_register(Client::register_of(2, 10), 200));
    const std::uint16_t values[] = {1, 2, 3};
    ASSERT_TRUE(client.write_registers(Client::register_of(1, 1), values));
    // The reply comes after the write is applied: no waiting needed.
    const std::vector<Universe> snapshot = server->snapshot();
    ASSERT_EQ(snapshot.size(), 2u);
    EXPECT_EQ(snapshot[1].slots[9], 200);
    EXPECT_EQ(snapshot[1].updated, kNow);
    EXPECT_EQ(snapshot[0].slots[0], 1);
    EXPECT_EQ(snapshot[0].slots[2], 3);
    const auto read = client.read_registers(Client::register_of(2, 9), 2);
    ASSERT_TRUE(read);
    EXPECT_EQ(*read, (std::vector<std::uint16_t>{0, 200}));
    EXPECT_EQ(server->stats().requests, 3u);
}

TEST(Server, RefusalsComeBackAsModbusExceptionsAndAreCounted) {
    auto server = start_server();
    Client client = connect(*server);
    const auto value = client.write_register(0, 256);
    ASSERT_FALSE(value);
    EXPECT_NE(value.error().message.find("Illegal data value"), std::string::npos) << value.error().message;
    const auto address = client.write_register(2 * 512, 1);
    ASSERT_FALSE(address);
    EXPECT_NE(address.error().message.find("Illegal data address"), std::string::npos) << address.error().message;
    const ServerStats stats = server->stats();
    EXPECT_EQ(stats.refused_value, 1u);
    EXPECT_EQ(stats.refused_address, 1u);
    for (const Universe& u : server->snapshot()) EXPECT_EQ(u.updated, Clock::time_point{});
    const auto status = client.read_input_registers(0, kStatusRegisters);
    ASSERT_TRUE(status);
    EXPECT_EQ((*status)[2], 1);  // connected clients
    EXPECT_EQ((*status)[3], 2);  // requests served before this one
    EXPECT_EQ((*status)[4], 2);  // refused
}

TEST(Server, CoilPressesArriveInOrder) {
    auto server = start_server();
    Client client = connect(*server);
    ASSERT_TRUE(client.press(Coil::snapshot));
    ASSERT_TRUE(client.press(Coil::go));
    EXPECT_EQ(server->take_presses(), (std::vector<Coil>{Coil::snapshot, Coil::go}));
    EXPECT_TRUE(server->take_presses().empty());
    server->report_snapshot(12);
    const auto status = client.read_input_registers(5, 1);
    ASSERT_TRUE(status);
    EXPECT_EQ((*status)[0], 12);
}

TEST(Server, SixteenClientsAtOnce) {
    auto server = start_server(1);
    constexpr int kClients = 16, kWrites = 20;
    std::vector<Client> clients;
    for (int i = 0; i < kClients; ++i) clients.push_back(connect(*server));
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == kClients; }));
    std::atomic<int> failures = 0;
    {
        std::vector<std::jthread> threads;
        for (int i = 0; i < kClients; ++i)
            threads.emplace_back([&, i] {
                for (int k = 0; k < kWrites; ++k)
                    if (!clients[static_cast<std::size_t>(i)].write_register(i, static_cast<std::uint16_t>(k + i)))
                        ++failures;
            });
    }
    EXPECT_EQ(failures, 0);
    const std::vector<Universe> snapshot = server->snapshot();
    for (int i = 0; i < kClients; ++i) EXPECT_EQ(snapshot[0].slots[static_cast<std::size_t>(i)], kWrites - 1 + i);
    EXPECT_EQ(server->stats().requests, static_cast<std::uint64_t>(kClients * kWrites));
}

TEST(Server, AStalledClientDoesNotDelayTheOthers) {
    auto server = start_server();
    RawSocket stalled(server->port());
    stalled.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06});  // half a frame, then nothing
    RawSocket silent(server->port());                                // connects, sends nothing
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 2; }));
    // A short response timeout: one blocked read on the server would make these fail.
    Client client = connect(*server, 200);
    for (int k = 0; k < 50; ++k) ASSERT_TRUE(client.write_register(5, static_cast<std::uint16_t>(k)));
    EXPECT_EQ(server->snapshot()[0].slots[5], 49);
    // The stalled frame, completed later, is still reassembled and answered.
    stalled.send({0x00, 0x07, 0x00, 0x80});
    EXPECT_EQ(stalled.receive(12), (Bytes{0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00, 0x07, 0x00, 0x80}));
    EXPECT_EQ(server->snapshot()[0].slots[7], 0x80);
}

TEST(Server, FramesSplitAndJoinedArbitrarily) {
    auto server = start_server();
    RawSocket raw(server->port());
    // Two requests in one write, the second cut in the middle of its header.
    raw.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00, 0x00, 0x00, 0x11, 0x00, 0x02, 0x00});
    EXPECT_EQ(raw.receive(12).size(), 12u);
    raw.send({0x00, 0x00, 0x06, 0x01, 0x03, 0x00, 0x00, 0x00, 0x01});
    EXPECT_EQ(raw.receive(11), (Bytes{0x00, 0x02, 0x00, 0x00, 0x00, 0x05, 0x01, 0x03, 0x02, 0x00, 0x11}));
}

TEST(Server, MalformedFrameClosesThatConnectionOnly) {
    auto server = start_server();
    Client client = connect(*server);
    RawSocket wrong_protocol(server->port());
    wrong_protocol.send({0x00, 0x01, 0x00, 0x01, 0x00, 0x06, 0x01, 0x06, 0x00, 0x00, 0x00, 0x01});
    EXPECT_TRUE(wrong_protocol.closed_by_peer());
    RawSocket lying(server->port());
    lying.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x07, 0x01, 0x06, 0x00, 0x00, 0x00, 0x01, 0x00});
    EXPECT_TRUE(lying.closed_by_peer());
    RawSocket huge(server->port());
    huge.send({0x00, 0x01, 0x00, 0x00, 0xFF, 0xFF});
    EXPECT_TRUE(huge.closed_by_peer());
    {
        RawSocket vanished(server->port());  // disconnects in the middle of a frame
        vanished.send({0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01});
    }
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 1; }));
    EXPECT_EQ(server->stats().malformed, 3u);
    ASSERT_TRUE(client.write_register(0, 9));
    EXPECT_EQ(server->snapshot()[0].slots[0], 9);
}

TEST(Server, AFullTableOfIdlePeersMakesRoomForANewConsole) {
    ManualClock clock;
    auto server = start_server(test_options(clock));
    std::vector<std::unique_ptr<RawSocket>> idle;  // connect, then never send a byte
    for (int k = 0; k < ServerOptions{}.max_clients; ++k) idle.push_back(std::make_unique<RawSocket>(server->port()));
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 64; }));
    clock.advance(kEvictableIdle);
    Client console = connect(*server);
    ASSERT_TRUE(console.write_register(Client::register_of(1, 1), 77));
    EXPECT_EQ(server->snapshot()[0].slots[0], 77);
    EXPECT_TRUE(idle[0]->closed_by_peer());  // the longest idle: all alike, so the first accepted
    const ServerStats stats = server->stats();
    EXPECT_EQ(stats.clients, 64);
    EXPECT_EQ(stats.evicted, 1u);
    EXPECT_EQ(stats.full, 0u);
    EXPECT_EQ(stats.idle_closed, 0u);
    EXPECT_EQ(stats.accepted, 65u);
    EXPECT_EQ(stats.refused(), 0u);
}

TEST(Server, AFullTableOfLiveConsolesClosesTheNewcomer) {
    ServerOptions options = test_options();  // the clock stands still: nobody is ever idle
    options.max_clients = 2;
    auto server = start_server(options);
    Client first = connect(*server), second = connect(*server);
    ASSERT_TRUE(first.write_register(0, 1));
    ASSERT_TRUE(second.write_register(1, 2));
    RawSocket newcomer(server->port());
    EXPECT_TRUE(newcomer.closed_by_peer());
    ASSERT_TRUE(wait_for([&] { return server->stats().full == 1; }));
    ASSERT_TRUE(first.write_register(0, 3));
    ASSERT_TRUE(second.write_register(1, 4));
    const ServerStats stats = server->stats();
    EXPECT_EQ(stats.clients, 2);
    EXPECT_EQ(stats.evicted, 0u);
    EXPECT_EQ(stats.refused(), 1u);
    const auto status = first.read_input_registers(4, 1);
    ASSERT_TRUE(status);
    EXPECT_EQ((*status)[0], 1);  // refused
}

TEST(Server, AnIdlePeerIsClosedAfterTheTimeout) {
    ManualClock clock;
    ServerOptions options = test_options(clock);
    options.idle_timeout = std::chrono::seconds(10);
    auto server = start_server(options);
    EXPECT_EQ(server->idle_timeout(), std::chrono::seconds(10));
    RawSocket idle(server->port());
    Client console = connect(*server);
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 2; }));
    // Just short of the timeout: the first request's wake-up looks at the idle peer and keeps
    // it; the second's reply comes after that look was published.
    clock.advance(std::chrono::seconds(10) - std::chrono::milliseconds(1));
    ASSERT_TRUE(console.write_register(0, 1));
    ASSERT_TRUE(console.write_register(0, 2));
    EXPECT_EQ(server->stats().clients, 2);
    EXPECT_EQ(server->stats().idle_closed, 0u);
    EXPECT_TRUE(idle.open_and_quiet());
    // At the timeout: closed, while the console (its last request 1 ms ago) stays.
    clock.advance(std::chrono::milliseconds(1));
    ASSERT_TRUE(console.write_register(0, 3));
    EXPECT_TRUE(idle.closed_by_peer());
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 1; }));
    EXPECT_EQ(server->stats().idle_closed, 1u);
    EXPECT_EQ(server->stats().refused(), 0u);
    ASSERT_TRUE(console.write_register(0, 4));
    EXPECT_EQ(server->snapshot()[0].slots[0], 4);
}

TEST(Server, OutOfDescriptorsTheConnectionPastTheLimitIsClosedAtOnce) {
    auto server = start_server();
    Client console = connect(*server);
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 1; }));  // accepted with a descriptor
    RawSocket extra;  // its descriptor made now, connected when there is none left
    {
        const DescriptorLimit limit(lowest_free_fd());
        extra.connect(server->port());
        EXPECT_TRUE(extra.closed_by_peer());  // the server gave up its spare descriptor for it
        ASSERT_TRUE(wait_for([&] { return server->stats().shed == 1; }));
        // Nothing left waiting: the I/O thread sleeps and serves the console as before.
        for (int k = 0; k < 20; ++k) ASSERT_TRUE(console.write_register(1, static_cast<std::uint16_t>(k)));
    }
    ServerStats stats = server->stats();
    EXPECT_EQ(stats.accept_backoffs, 0u);
    EXPECT_EQ(stats.shed, 1u);
    EXPECT_EQ(stats.accepted, 1u);
    EXPECT_EQ(stats.refused(), 1u);
    // The spare was taken back: the next shortage is shed the same way.
    {
        RawSocket second;
        const DescriptorLimit limit(lowest_free_fd());
        second.connect(server->port());
        EXPECT_TRUE(second.closed_by_peer());
        ASSERT_TRUE(wait_for([&] { return server->stats().shed == 2; }));
    }
    Client later = connect(*server);
    ASSERT_TRUE(later.write_register(2, 5));
    stats = server->stats();
    EXPECT_EQ(stats.accept_backoffs, 0u);
    EXPECT_EQ(stats.accepted, 2u);
    EXPECT_EQ(stats.clients, 2);
}

TEST(Server, OutOfDescriptorsWithNoneSpareTheListenerRests) {
    ManualClock clock;
    const int first_free = lowest_free_fd();  // every descriptor of the server lies above it
    auto server = start_server(test_options(clock));
    Client console = connect(*server);
    ASSERT_TRUE(wait_for([&] { return server->stats().clients == 1; }));
    RawSocket waiting;
    {
        const DescriptorLimit limit(first_free);  // the spare's descriptor is no use either
        waiting.connect(server->port());
        ASSERT_TRUE(wait_for([&] { return server->stats().accept_backoffs == 1; }));
        for (int k = 0; k < 20; ++k) ASSERT_TRUE(console.write_register(1, static_cast<std::uint16_t>(k)));
        // The clock stands still, so the listener still rests: not one more accept() was tried,
        // where a spin would have failed thousands of times by now.
        EXPECT_EQ(server->stats().accept_backoffs, 1u);
        EXPECT_EQ(server->stats().shed, 0u);
    }
    // Descriptors again and the rest over: the connection that waited is accepted and served.
    clock.advance(kAcceptBackoff);
    const Bytes write{0x00, 0x01, 0x00, 0x00, 0x00, 0x06, 0x01, 0x06, 0x00, 0x02, 0x00, 0x2A};
    waiting.send(write);
    EXPECT_EQ(waiting.receive(write.size()), write);
    EXPECT_EQ(server->snapshot()[0].slots[2], 0x2A);
    const ServerStats stats = server->stats();
    EXPECT_EQ(stats.accept_backoffs, 1u);
    EXPECT_EQ(stats.accepted, 2u);
    EXPECT_EQ(stats.refused(), 0u);
}

TEST(Server, ASnapshotFloodLeavesOnePressPending) {
    auto server = start_server();
    RawSocket raw(server->port());
    constexpr int kPresses = 2000;
    Bytes burst;  // 2,000 presses of SNAPSHOT in one write
    for (int k = 0; k < kPresses; ++k)
        burst.insert(burst.end(), {static_cast<std::uint8_t>(k >> 8), static_cast<std::uint8_t>(k & 0xFF), 0x00, 0x00,
                                   0x00, 0x06, 0x01, 0x05, 0x00, 0x03, 0xFF, 0x00});
    raw.send(burst);
    EXPECT_EQ(raw.receive(burst.size()), burst);  // each answered as a write of the coil is
    // The status registers: 1 client, 2,000 requests, none refused, 1,999 presses coalesced.
    raw.send({0x12, 0x34, 0x00, 0x00, 0x00, 0x06, 0x01, 0x04, 0x00, 0x00, 0x00, 0x07});
    EXPECT_EQ(raw.receive(23), (Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x11, 0x01, 0x04, 0x0E, 0x00, 0x00, 0x00,
                                      0x00, 0x00, 0x01, 0x07, 0xD0, 0x00, 0x00, 0x00, 0x00, 0x07, 0xCF}));
    EXPECT_EQ(server->take_presses(), (std::vector<Coil>{Coil::snapshot}));
    EXPECT_EQ(server->stats().presses[3], 2000u);
    EXPECT_EQ(server->stats().snapshots_coalesced, 1999u);
    // Once taken, the next SNAPSHOT is pending again; the other coils are never coalesced.
    Client client = connect(*server);
    for (const Coil coil : {Coil::snapshot, Coil::go, Coil::snapshot, Coil::go}) ASSERT_TRUE(client.press(coil));
    EXPECT_EQ(server->take_presses(), (std::vector<Coil>{Coil::snapshot, Coil::go, Coil::go}));
    const auto status = client.read_input_registers(6, 1);
    ASSERT_TRUE(status);
    EXPECT_EQ((*status)[0], 2000);
}

TEST(Server, PortInUseIsOneClearError) {
    auto first = start_server();
    ServerOptions options;
    options.port = first->port();
    const auto second = Server::start(options);
    ASSERT_FALSE(second);
    EXPECT_EQ(second.error().message, "127.0.0.1:" + std::to_string(first->port()) + ": address already in use");
}

TEST(Server, IdleTimeoutMustBePositive) {
    ServerOptions options = test_options();
    options.idle_timeout = Clock::duration::zero();
    const auto server = Server::start(options);
    ASSERT_FALSE(server);
    EXPECT_EQ(server.error().message, "idle timeout: 0 s is not above 0 and at most 24 h");
}

TEST(Server, ParseEndpoint) {
    const auto ok = parse_endpoint("127.0.0.1:1502");
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->first, "127.0.0.1");
    EXPECT_EQ(ok->second, 1502);
    EXPECT_FALSE(parse_endpoint("127.0.0.1"));
    EXPECT_FALSE(parse_endpoint("127.0.0.1:70000"));
    EXPECT_FALSE(parse_endpoint("localhost:1502"));
}

// --- access control ------------------------------------------------------------------------

TEST(Access, ParsesCidr) {
    const auto net = parse_ipv4_network("10.1.2.0/24");
    ASSERT_TRUE(net) << net.error().message;
    EXPECT_EQ(net->address, 0x0A010200u);
    EXPECT_EQ(net->prefix, 24);
    EXPECT_EQ(parse_ipv4_network("10.1.2.77/24")->address, 0x0A010200u);  // host bits cleared
    EXPECT_EQ(parse_ipv4_network("0.0.0.0/0")->prefix, 0);
    EXPECT_EQ(parse_ipv4_network("127.0.0.1/32")->address, 0x7F000001u);
    for (const char* bad : {"10.0.0.0/33", "10.0.0.0", "10.0.0/8", "10.0.0.0/", "10.0.0.0/-1", "10.0.0.0/8x",
                            "localhost/8", "256.0.0.0/8", "/8", ""})
        EXPECT_FALSE(parse_ipv4_network(bad)) << bad;
    EXPECT_EQ(parse_ipv4_network("10.0.0.0/33").error().message, "\"10.0.0.0/33\" is not an IPv4 network (A.B.C.D/N)");
}

TEST(Access, Matches) {
    const Ipv4Network loopback = *parse_ipv4_network("127.0.0.0/8");
    const Ipv4Network lan = *parse_ipv4_network("10.1.2.0/24");
    const Ipv4Network host = *parse_ipv4_network("192.168.0.7/32");
    const Ipv4Network any = *parse_ipv4_network("0.0.0.0/0");
    EXPECT_TRUE(loopback.contains(*parse_ipv4_address("127.0.0.1")));
    EXPECT_TRUE(loopback.contains(*parse_ipv4_address("127.255.255.255")));
    EXPECT_FALSE(loopback.contains(*parse_ipv4_address("128.0.0.1")));
    EXPECT_TRUE(lan.contains(*parse_ipv4_address("10.1.2.255")));
    EXPECT_FALSE(lan.contains(*parse_ipv4_address("10.1.3.0")));
    EXPECT_TRUE(host.contains(*parse_ipv4_address("192.168.0.7")));
    EXPECT_FALSE(host.contains(*parse_ipv4_address("192.168.0.6")));
    EXPECT_TRUE(any.contains(*parse_ipv4_address("8.8.8.8")));
    const std::uint32_t peer = *parse_ipv4_address("10.1.2.3");
    EXPECT_TRUE(peer_allowed({}, peer));  // nothing given: everyone
    const std::vector<Ipv4Network> both{loopback, lan};
    EXPECT_TRUE(peer_allowed(both, peer));
    EXPECT_TRUE(peer_allowed(both, *parse_ipv4_address("127.0.0.1")));
    EXPECT_FALSE(peer_allowed(both, *parse_ipv4_address("10.2.0.1")));
}

TEST(Access, ServerOptionsNameTheOption) {
    const std::vector<std::string> allow{"127.0.0.0/8", "10.0.0.0/33"};
    const auto bad = server_options("127.0.0.1:1502", allow, 8);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().message, "--allow: \"10.0.0.0/33\" is not an IPv4 network (A.B.C.D/N)");
    EXPECT_EQ(server_options("127.0.0.1", {}, 8).error().message.rfind("--listen: ", 0), 0u);
    EXPECT_FALSE(server_options("127.0.0.1:1502", {}, 0));
    const auto ok = server_options("0.0.0.0:1503", std::span(allow).first(1), 4);
    ASSERT_TRUE(ok) << ok.error().message;
    EXPECT_EQ(ok->host, "0.0.0.0");
    EXPECT_EQ(ok->port, 1503);
    EXPECT_EQ(ok->universes, 4);
    EXPECT_EQ(ok->allow, (std::vector<Ipv4Network>{*parse_ipv4_network("127.0.0.0/8")}));
    EXPECT_EQ(ok->idle_timeout, std::chrono::seconds(30));
}

TEST(Access, IdleTimeoutIsValidated) {
    const auto message = [](double seconds) {
        return server_options("127.0.0.1:1502", {}, 8, seconds).error().message;
    };
    EXPECT_EQ(message(0.5), "--idle-timeout: 0.5 is not 1..3600 (seconds)");
    EXPECT_EQ(message(3601), "--idle-timeout: 3601 is not 1..3600 (seconds)");
    EXPECT_EQ(message(std::numeric_limits<double>::quiet_NaN()), "--idle-timeout: nan is not 1..3600 (seconds)");
    EXPECT_EQ(message(std::numeric_limits<double>::infinity()), "--idle-timeout: inf is not 1..3600 (seconds)");
    const auto ok = server_options("127.0.0.1:1502", {}, 8, 2.5);
    ASSERT_TRUE(ok) << ok.error().message;
    EXPECT_EQ(ok->idle_timeout, std::chrono::milliseconds(2500));
}

std::unique_ptr<Server> start_server_allowing(const std::string& network) {
    ServerOptions options;
    options.port = 0;
    options.universes = 1;
    options.allow.push_back(*parse_ipv4_network(network));
    auto server = Server::start(options);
    EXPECT_TRUE(server) << server.error().message;
    return std::move(*server);
}

TEST(Access, LoopbackRefusedWhenOnlyTenIsAllowed) {
    auto server = start_server_allowing("10.0.0.0/8");
    RawSocket raw(server->port());
    EXPECT_TRUE(raw.closed_by_peer());
    EXPECT_TRUE(wait_for([&] { return server->stats().not_allowed == 1; }));
    const ServerStats stats = server->stats();
    EXPECT_EQ(stats.accepted, 0u);
    EXPECT_EQ(stats.refused(), 1u);
    EXPECT_EQ(stats.clients, 0);
}

TEST(Access, LoopbackAcceptedWhenLoopbackIsAllowed) {
    auto server = start_server_allowing("127.0.0.0/8");
    Client client = connect(*server);
    ASSERT_TRUE(client.write_register(Client::register_of(1, 1), 7));
    EXPECT_EQ(server->snapshot()[0].slots[0], 7);
    EXPECT_EQ(server->stats().not_allowed, 0u);
    EXPECT_EQ(server->stats().accepted, 1u);
    auto exact = start_server_allowing("127.0.0.1/32");  // the peer the server sees
    Client second = connect(*exact);
    EXPECT_TRUE(second.write_register(Client::register_of(1, 2), 8));
}

}  // namespace
}  // namespace previs::control
