// The stage following the network: a write through a libmodbus client to a running server
// changes a fixture's decoded state; fixtures in universes nobody wrote keep the show's look.
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "previs/control/client.hpp"
#include "previs/control/network_state.hpp"
#include "previs/control/server.hpp"
#include "previs/io/show_file.hpp"

namespace previs::control {
namespace {

int dimmer_offset(const Show& show, std::size_t fixture) {
    const Fixture& f = show.rig.fixtures[fixture];
    const DmxMode* mode = show.rig.types[f.type].find_mode(f.mode);
    for (const DmxChannel& c : mode->channels)
        if (c.attribute == Attribute::Dimmer) return c.coarse;
    return -1;
}

TEST(NetworkState, AWriteChangesTheDecodedFixture) {
    auto show = io::load_show(PREVIS_SOURCE_DIR "/venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;
    ASSERT_GE(show->rig.fixtures.size(), 2u);
    const std::size_t target = 0;
    const Fixture& f = show->rig.fixtures[target];
    const int offset = dimmer_offset(*show, target);
    ASSERT_GE(offset, 0);

    ServerOptions options;
    options.port = 0;
    options.universes = 8;
    auto server = Server::start(options);
    ASSERT_TRUE(server) << server.error().message;
    std::vector<FixtureState> base = show->fixture_states;
    for (FixtureState& s : base) s.dimmer = 0.25f;
    Stage stage(base);
    const auto now = [] { return Stage::Clock::now(); };

    follow_network(show->rig, (*server)->snapshot(), stage);
    std::vector<FixtureState> states = stage.resolve(now());
    for (std::size_t i = 0; i < states.size(); ++i) EXPECT_EQ(states[i].dimmer, 0.25f);

    auto client = Client::connect("127.0.0.1", (*server)->port());
    ASSERT_TRUE(client) << client.error().message;
    ASSERT_TRUE(client->write_register(Client::register_of(f.universe, f.address + offset), 255));
    follow_network(show->rig, (*server)->snapshot(), stage);
    states = stage.resolve(now());
    EXPECT_GT(states[target].dimmer, 0.99f);
    EXPECT_EQ(stage.controller(target, Param::Dimmer, now()), Source::network);
    for (std::size_t i = 0; i < states.size(); ++i) {
        if (show->rig.fixtures[i].universe == f.universe) continue;
        EXPECT_EQ(states[i].dimmer, 0.25f) << "fixture " << show->rig.fixtures[i].number;
        EXPECT_EQ(stage.controller(i, Param::Dimmer, now()), std::nullopt);
    }
    // The rest of that universe now follows the network: other fixtures there are dark (slot 0).
    for (std::size_t i = 0; i < states.size(); ++i) {
        if (i != target && show->rig.fixtures[i].universe == f.universe) {
            EXPECT_EQ(states[i].dimmer, 0.0f);
        }
    }
}

// `previs console`, run as a program against an in-process server.
struct ConsoleRun {
    int status = -1;
    std::string output;  // stdout and stderr
};
ConsoleRun run_console(const std::string& arguments) {
    ConsoleRun run;
    FILE* pipe = ::popen((std::string(PREVIS_BINARY) + " console " + arguments + " 2>&1").c_str(), "r");
    if (!pipe) return run;
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
    run.status = ::pclose(pipe);
    return run;
}

TEST(Console, SetWritesTheSlots) {
    ServerOptions options;
    options.port = 0;
    options.universes = 2;
    auto server = Server::start(options);
    ASSERT_TRUE(server) << server.error().message;
    const std::string where = "--connect 127.0.0.1:" + std::to_string((*server)->port());
    const ConsoleRun ok = run_console(where + " --set 1.4=255,2.512=7 --snapshot");
    EXPECT_EQ(ok.status, 0) << ok.output;
    EXPECT_EQ(ok.output, "1.4=255\n2.512=7\nsnapshot\n");
    const std::vector<Universe> universes = (*server)->snapshot();
    EXPECT_EQ(universes[0].slots[3], 255);
    EXPECT_EQ(universes[1].slots[511], 7);
    EXPECT_EQ((*server)->take_presses(), std::vector<Coil>{Coil::snapshot});
}

TEST(Console, ReportsRefusals) {
    ServerOptions options;
    options.port = 0;
    options.universes = 2;
    auto server = Server::start(options);
    ASSERT_TRUE(server) << server.error().message;
    const std::string where = "127.0.0.1:" + std::to_string((*server)->port());
    // Universe 3 is past the two served: the server refuses it, the other write still lands.
    const ConsoleRun refused = run_console("--connect " + where + " --set 3.1=1,1.1=9");
    EXPECT_NE(refused.status, 0);
    EXPECT_EQ(refused.output, "previs: 3.1=1 refused: " + where + ": write register 1024: Illegal data address\n"
                              "1.1=9\n");
    EXPECT_EQ((*server)->snapshot()[0].slots[0], 9);
    const ConsoleRun bad = run_console("--connect " + where + " --set 1.1=256");
    EXPECT_NE(bad.status, 0);
    EXPECT_EQ(bad.output, "previs: --set: \"1.1=256\": value 256 is not 0..255\n");
    EXPECT_EQ((*server)->stats().requests, 2u);
}

// `previs serve` as a child process, its stdout read line by line with a deadline.
class ServeProcess {
public:
    explicit ServeProcess(const std::vector<std::string>& arguments) {
        int fds[2];
        if (::pipe(fds) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(fds[1], STDOUT_FILENO);
            ::close(fds[0]);
            ::close(fds[1]);
            std::vector<char*> argv{const_cast<char*>(PREVIS_BINARY), const_cast<char*>("serve")};
            for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(PREVIS_BINARY, argv.data());
            ::_exit(127);
        }
        ::close(fds[1]);
        out_ = fds[0];
    }
    ~ServeProcess() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        if (out_ >= 0) ::close(out_);
    }
    // The next line of stdout, or "" once the deadline passes or the output ends.
    std::string line(std::chrono::seconds timeout = std::chrono::seconds(30)) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        for (;;) {
            if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
                std::string l = pending_.substr(0, nl);
                pending_.erase(0, nl + 1);
                return l;
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return "";
            pollfd p{out_, POLLIN, 0};
            if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return "";
            char buffer[256];
            const ssize_t n = ::read(out_, buffer, sizeof buffer);
            if (n <= 0) return "";
            pending_.append(buffer, static_cast<std::size_t>(n));
        }
    }
    int interrupt_and_wait() {  // the exit status after SIGINT
        ::kill(pid_, SIGINT);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

private:
    pid_t pid_ = -1;
    int out_ = -1;
    std::string pending_;
};

double mean_level(const std::filesystem::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) return -1.0;
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data())) return -1.0;
    double sum = 0;
    for (float v : pixels) sum += v;
    return sum / static_cast<double>(pixels.size());
}

// The whole path: console writes -> server -> decoded rig -> render -> the SNAPSHOT coil's PNG.
TEST(Serve, TheStageFollowsTheNetworkAndSnapshotsIt) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("previs-serve-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto show = io::load_show(PREVIS_SOURCE_DIR "/venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;

    ServeProcess serve({PREVIS_SOURCE_DIR "/venues/demo/show.json", "--listen", "127.0.0.1:0",
                        "--snapshots", dir.string(), "--size", "160x90"});
    const std::string listening = serve.line();
    ASSERT_EQ(listening.rfind("listening on 127.0.0.1:", 0), 0u) << listening;
    const int port = std::stoi(listening.substr(listening.rfind(':') + 1));
    auto client = Client::connect("127.0.0.1", port, 5000);
    ASSERT_TRUE(client) << client.error().message;

    // Every fixture at its channels' defaults (shutter open, iris open) with the dimmer at
    // `value`, written one fixture per request, then a snapshot.
    auto dimmers_and_snapshot = [&](std::uint16_t value) {
        for (const Fixture& f : show->rig.fixtures) {
            const DmxMode* mode = show->rig.types[f.type].find_mode(f.mode);
            std::vector<std::uint16_t> slots(static_cast<std::size_t>(mode->footprint), 0);
            for (const DmxChannel& c : mode->channels) {
                const std::uint32_t v = c.attribute == Attribute::Dimmer ? (c.fine ? value * 257u : value)
                                                                         : c.default_value;
                if (c.fine) {
                    slots[static_cast<std::size_t>(c.coarse)] = static_cast<std::uint16_t>(v >> 8);
                    slots[static_cast<std::size_t>(*c.fine)] = static_cast<std::uint16_t>(v & 0xFF);
                } else {
                    slots[static_cast<std::size_t>(c.coarse)] = static_cast<std::uint16_t>(v);
                }
            }
            EXPECT_TRUE(client->write_registers(Client::register_of(f.universe, f.address), slots));
        }
        EXPECT_TRUE(client->press(Coil::snapshot));
        return serve.line();
    };
    const std::string bright = dimmers_and_snapshot(255);
    EXPECT_EQ(bright, (dir / "snapshot-0001.png").string());
    const std::string dark = dimmers_and_snapshot(0);
    EXPECT_EQ(dark, (dir / "snapshot-0002.png").string());
    const auto status = client->read_input_registers(0, kStatusRegisters);
    ASSERT_TRUE(status);
    EXPECT_GT((*status)[0], 0);  // frames rendered
    EXPECT_EQ((*status)[5], 2);  // the last snapshot's number
    EXPECT_GT(mean_level(bright), mean_level(dark) + 0.005);
    EXPECT_EQ(serve.interrupt_and_wait(), 0);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace previs::control
