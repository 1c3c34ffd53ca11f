// OLA as the console: olad's E1.31 output (OLA's own sender code, not previs's) drives NetInput.
// Each olad is started by the test in a config folder of its own, with only the E1.31 plugin, one
// output port patched to universe 1 and its RPC on a free port; DMX reaches it through libola's
// StreamingClient. olad refuses to run as root, so as root it runs as nobody. OLA 0.10's E1.31
// plugin never uses the loopback interface: it multicasts from the first other IPv4 interface,
// which NetInput then listens on (the multicast loops back to this host). As root the tests run
// in a network namespace of their own (OwnNetwork, below) whose only such interface is a veth
// end with a private address, so that they run on a machine with loopback only (CI) and nothing
// they send leaves the namespace; otherwise on this machine's first interface, skipped without
// one. No fixed sleeps: conditions are awaited with a deadline.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ola/DmxBuffer.h>
#include <ola/Logging.h>
#include <ola/client/StreamingClient.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <thread>

#include "previs/control/net_input.hpp"
#include "previs/core/network_source.hpp"
#include "previs/core/stage.hpp"
#include "rig_builders.hpp"

namespace previs::control {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

bool wait_for(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 10s) {
    const auto deadline = Clock::now() + timeout;
    while (!condition()) {
        if (Clock::now() > deadline) return false;
        std::this_thread::sleep_for(1ms);
    }
    return true;
}

// As root, a network namespace for the whole test process, made before any thread or olad starts
// (every thread and child made later is in it): loopback up, and a veth pair previs0-previs1, up,
// previs0 10.99.0.1/24 with the multicast route, the interface OLA and NetInput then use.
class OwnNetwork : public ::testing::Environment {
public:
    void SetUp() override {
        if (::geteuid() != 0) return;
        if (::unshare(CLONE_NEWNET) != 0) {
            std::fprintf(stderr, "OlaLoopback: no network namespace (unshare: %s); this machine's interfaces\n",
                         std::strerror(errno));
            return;
        }
        const char* setup =
            "ip link set lo up && ip link add previs0 type veth peer name previs1 && "
            "ip addr add 10.99.0.1/24 dev previs0 && ip link set previs1 up && ip link set previs0 up && "
            "ip route add 224.0.0.0/4 dev previs0";
        ASSERT_EQ(std::system(setup), 0) << "the network namespace's interfaces (iproute2's ip): " << setup;
    }
};
[[maybe_unused]] ::testing::Environment* const own_network = ::testing::AddGlobalTestEnvironment(new OwnNetwork);

// The address OLA's E1.31 plugin picks: the first IPv4 interface that is up and not loopback.
std::optional<std::string> first_other_interface() {
    ifaddrs* list = nullptr;
    if (::getifaddrs(&list) != 0) return std::nullopt;
    std::optional<std::string> found;
    for (const ifaddrs* a = list; a && !found; a = a->ifa_next) {
        if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET || (a->ifa_flags & IFF_LOOPBACK) ||
            !(a->ifa_flags & IFF_UP))
            continue;
        char text[INET_ADDRSTRLEN];
        ::inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
        found = text;
    }
    ::freeifaddrs(list);
    return found;
}

// A TCP port free now on loopback.
int free_tcp_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

// One olad sending E1.31 universe 1 under its own CID and source name.
class Olad {
public:
    Olad(const fs::path& dir, const std::string& interface, int cid_last, const std::string& name)
        : dir_(dir), rpc_port_(free_tcp_port()) {
        fs::create_directories(dir_);
        ::chmod(dir_.c_str(), 0777);  // olad, as nobody, saves its preferences there
        // Every other plugin off: none of them probes serial ports or opens sockets of its own.
        for (const char* plugin :
             {"artnet",  "dummy",   "espnet",           "ftdidmx", "gpio",     "karate",   "kinet",
              "milinst", "opendmx", "openpixelcontrol", "osc",     "pathport", "renard",   "sandnet",
              "shownet", "spi",     "stageprofi",       "uartdmx", "usbdmx",   "usbserial"})
            std::ofstream(dir_ / ("ola-" + std::string(plugin) + ".conf")) << "enabled = false\n";
        char cid[37];
        std::snprintf(cid, sizeof cid, "00000000-0000-0000-0000-%012d", cid_last);
        std::ofstream(dir_ / "ola-e131.conf")
            << "enabled = true\nip = " << interface << "\ninput_ports = 0\noutput_ports = 1\ncid = " << cid
            << "\nprepend_hostname = false\nignore_preview = true\n";
        // The E1.31 plugin (11), device 1, output port 0 -> universe 1, its priority inherited from
        // the data sent to the universe.
        std::ofstream(dir_ / "ola-port.conf") << "11-1-O-0 = 1\n";
        std::ofstream(dir_ / "ola-universe.conf") << "uni_1_name = " << name << "\n";
        // Made before the fork: the child of a threaded process (NetInput's) may only exec.
        const std::string port = std::to_string(rpc_port_), config = dir_.string(),
                          log_file = (dir_ / "olad.log").string();
        pid_ = ::fork();
        if (pid_ == 0) {
            const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(log, STDOUT_FILENO);
            ::dup2(log, STDERR_FILENO);
            const char* olad[] = {
                "olad", "-c", config.c_str(), "-r", port.c_str(), "--no-http", "--no-register-with-dns-sd",
                "-l",   "2",  nullptr};
            if (::geteuid() == 0) {
                const char* as_nobody[] = {"setpriv",
                                           "--reuid=65534",
                                           "--regid=65534",
                                           "--clear-groups",
                                           "olad",
                                           "-c",
                                           config.c_str(),
                                           "-r",
                                           port.c_str(),
                                           "--no-http",
                                           "--no-register-with-dns-sd",
                                           "-l",
                                           "2",
                                           nullptr};
                ::execvp("setpriv", const_cast<char**>(as_nobody));
            } else {
                ::execvp("olad", const_cast<char**>(olad));
            }
            ::_exit(127);
        }
    }
    ~Olad() { stop(SIGTERM); }
    Olad(const Olad&) = delete;
    Olad& operator=(const Olad&) = delete;

    // Connects once olad answers (it takes a moment to start).
    bool connect() {
        ola::client::StreamingClient::Options options;
        options.auto_start = false;  // the test started it; never another one
        options.server_port = static_cast<std::uint16_t>(rpc_port_);
        return wait_for([&] {
            client_ = std::make_unique<ola::client::StreamingClient>(options);
            return client_->Setup();
        });
    }
    bool send(std::vector<std::uint8_t> slots, std::uint8_t priority) {
        ola::DmxBuffer buffer(slots.data(), static_cast<unsigned>(slots.size()));
        ola::client::StreamingClient::SendArgs args;
        args.priority = priority;
        return client_->SendDMX(1, buffer, args);
    }
    // SIGKILL: the source stops without a stream-terminated packet, as a console unplugged.
    void stop(int signal) {
        if (pid_ <= 0) return;
        client_.reset();
        ::kill(pid_, signal);
        ::waitpid(pid_, nullptr, 0);
        pid_ = -1;
    }
    std::string log() const {
        std::ifstream in(dir_ / "olad.log");
        return {std::istreambuf_iterator<char>(in), {}};
    }

private:
    fs::path dir_;
    int rpc_port_;
    pid_t pid_ = -1;
    std::unique_ptr<ola::client::StreamingClient> client_;
};

struct OlaLoopback : ::testing::Test {
    fs::path dir = fs::temp_directory_path() / ("previs-ola-" + std::to_string(::getpid()));
    std::string interface;
    std::unique_ptr<NetInput> input;

    void SetUp() override {
        // Quiet: each try to connect before olad listens would log a line.
        ola::InitLogging(ola::OLA_LOG_FATAL, ola::OLA_LOG_STDERR);
        const auto found = first_other_interface();
        if (!found) GTEST_SKIP() << "no IPv4 interface besides loopback: OLA 0.10's E1.31 plugin cannot send";
        interface = *found;
        fs::remove_all(dir);
        fs::create_directories(dir);
        ::chmod(dir.c_str(), 0777);
        NetInputOptions options;
        options.interface = interface;  // an explicit interface: where OLA multicasts
        options.map.sacn = {1};
        auto started = NetInput::start(options);
        ASSERT_TRUE(started) << started.error().message;
        input = std::move(*started);
    }
    void TearDown() override {
        input.reset();
        fs::remove_all(dir);
    }
};

std::vector<std::uint8_t> slots(std::uint8_t first, std::uint8_t second) { return {first, second, 0, 0}; }

TEST_F(OlaLoopback, AUniverseSentArrivesInTheStage) {
    Olad olad(dir / "a", interface, 1, "ola console");
    ASSERT_TRUE(olad.connect()) << olad.log();
    // olad sends what it is given, and refreshes it: until it has arrived.
    ASSERT_TRUE(wait_for([&] { return olad.send(slots(200, 17), 100) && input->snapshot()[0].slots[0] == 200; }))
        << olad.log();
    EXPECT_EQ(input->snapshot()[0].slots[1], 17);
    const auto sources = input->sources();
    ASSERT_EQ(sources.size(), 1u);
    EXPECT_EQ(sources[0].protocol, Protocol::sacn);
    EXPECT_EQ(sources[0].priority, 100);
    EXPECT_EQ(input->stats().malformed, 0u);

    // The stage: a one-channel dimmer at universe 1, slot 1 follows it.
    Rig rig;
    rig.types.push_back(previs::test::dimmer_type());
    Fixture f;
    f.mode = "1ch";
    rig.fixtures.push_back(f);
    Stage stage(std::vector<FixtureState>(1));
    follow_network(rig, input->snapshot(), stage);
    EXPECT_NEAR(stage.resolve(Stage::Clock::now())[0].dimmer, 200.0f / 255.0f, 1e-6f);
}

// olad sends a universe when it is given data, so each source is given its data at 25 Hz, as a
// console's output refreshes.
struct Refresher {
    std::jthread thread;
    Refresher(Olad& olad, std::vector<std::uint8_t> data, std::uint8_t priority)
        : thread([&olad, data, priority](std::stop_token stop) {
              while (!stop.stop_requested()) {
                  olad.send(data, priority);
                  std::this_thread::sleep_for(40ms);
              }
          }) {}
};

TEST_F(OlaLoopback, TwoSourcesResolveByPriorityAndAStoppedOneTimesOut) {
    Olad low(dir / "low", interface, 1, "low"), high(dir / "high", interface, 2, "high");
    ASSERT_TRUE(low.connect()) << low.log();
    ASSERT_TRUE(high.connect()) << high.log();
    const Refresher low_refresh(low, slots(255, 255), 100);
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[0].slots[0] == 255; })) << low.log();
    std::optional<Refresher> high_refresh(std::in_place, high, slots(40, 0), 150);
    // The higher priority wins the whole universe, even its lower slots.
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[0].slots[0] == 40; })) << high.log();
    EXPECT_EQ(input->snapshot()[0].slots[1], 0);
    EXPECT_EQ(input->snapshot()[0].priority, 150);
    EXPECT_EQ(input->sources().size(), 2u);
    // The high one stops without a word: 2.5 s after its last packet the low one has the universe.
    high_refresh.reset();
    const auto stopped = Clock::now();
    high.stop(SIGKILL);
    ASSERT_TRUE(wait_for([&] { return input->snapshot()[0].slots[0] == 255; }));
    const double after_s = std::chrono::duration<double>(Clock::now() - stopped).count();
    EXPECT_GE(after_s, 2.4);  // its last packet left at most 40 ms before it stopped
    EXPECT_LT(after_s, 3.0);  // silent sources are looked for every 100 ms
    EXPECT_EQ(input->snapshot()[0].priority, 100);
    EXPECT_EQ(input->stats().timed_out, 1u);
    EXPECT_EQ(input->sources().size(), 1u);
}

}  // namespace
}  // namespace previs::control
