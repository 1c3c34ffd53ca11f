// The stage following the network: a write through a libmodbus client to a running server
// changes a fixture's decoded state; fixtures in universes nobody wrote keep the show's look.
// `previs serve` followed, snapshotted, played from its coils, and its snapshot equal to a still.
// `previs console` against in-process servers: one-shot writes, and chases that move only the
// fixtures named, count refusals, and reconnect when the server goes and comes back.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "loopback_server.hpp"
#include "previs/control/modbus_client.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/control/net_input.hpp"
#include "previs/core/network_source.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/io/show_file.hpp"
#include "net_input_support.hpp"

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
    EXPECT_EQ(refused.output, "previs: 3.1=1 refused: " + where +
                                  ": write register 1024: Illegal data address\n"
                                  "1.1=9\n");
    EXPECT_EQ((*server)->snapshot()[0].slots[0], 9);
    const ConsoleRun bad = run_console("--connect " + where + " --set 1.1=256");
    EXPECT_NE(bad.status, 0);
    EXPECT_EQ(bad.output, "previs: --set: \"1.1=256\": value 256 is not 0..255\n");
    EXPECT_EQ((*server)->stats().requests, 2u);
}

// `previs serve` or `previs console` as a child process, its stdout (and, when asked, its stderr)
// read line by line with a deadline.
class PrevisProcess {
public:
    PrevisProcess(const char* command, const std::vector<std::string>& arguments, bool with_stderr = false) {
        // `serve` has a GL context: as every process with one (tests/CMakeLists.txt), a sanitizer
        // build checks it for addresses and undefined behaviour, not for leaks, which the GL
        // drivers' libraries make without frames to name them by. The environment is made before
        // the fork: the child of a threaded process may only exec.
        const bool with_context = std::string_view(command) == "serve";
        std::vector<std::string> environment;
        for (char** e = environ; *e; ++e)
            if (!with_context || std::string_view(*e).rfind("ASAN_OPTIONS=", 0) != 0) environment.emplace_back(*e);
        if (with_context) environment.emplace_back("ASAN_OPTIONS=detect_leaks=0:abort_on_error=1");
        std::vector<char*> envp;
        for (std::string& e : environment) envp.push_back(e.data());
        envp.push_back(nullptr);
        int fds[2];
        if (::pipe(fds) != 0) return;
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(fds[1], STDOUT_FILENO);
            if (with_stderr) ::dup2(fds[1], STDERR_FILENO);
            ::close(fds[0]);
            ::close(fds[1]);
            std::vector<char*> argv{const_cast<char*>(PREVIS_BINARY), const_cast<char*>(command)};
            for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execve(PREVIS_BINARY, argv.data(), envp.data());
            ::_exit(127);
        }
        ::close(fds[1]);
        out_ = fds[0];
    }
    ~PrevisProcess() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        if (out_ >= 0) ::close(out_);
    }
    // The next line it wrote, or "" once the deadline passes or the output ends.
    std::string line(std::chrono::seconds timeout = std::chrono::seconds(30)) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        for (;;) {
            if (const auto nl = pending_.find('\n'); nl != std::string::npos) {
                std::string l = pending_.substr(0, nl);
                pending_.erase(0, nl + 1);
                return l;
            }
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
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
        return wait();
    }
    int wait() {  // the exit status once it ends by itself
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
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("previs-serve-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto show = io::load_show(PREVIS_SOURCE_DIR "/venues/demo/show.json");
    ASSERT_TRUE(show) << show.error().message;

    PrevisProcess serve("serve", {PREVIS_SOURCE_DIR "/venues/demo/show.json", "--listen", "127.0.0.1:0", "--snapshots",
                                  dir.string(), "--size", "160x90"});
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
                const std::uint32_t v =
                    c.attribute == Attribute::Dimmer ? (c.fine ? value * 257u : value) : c.default_value;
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

// ---------------------------------------------------------------------------------------------
// `previs console --chase`

const std::string kDemoShow = PREVIS_SOURCE_DIR "/venues/demo/show.json";

// Polls `condition` until it holds or `timeout` passes.
template <class Condition>
bool eventually(Condition condition, std::chrono::seconds timeout = std::chrono::seconds(20)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!condition()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

// Two universes, as the demo rig is patched.
std::unique_ptr<Server> start_server(int port, int universes = 2) { return test::start_server(port, universes); }

// A port nobody listens on now: bound, then closed again.
int free_port() { return start_server(0)->port(); }

// The frame count a chase's summary line gives; -1 if it is not one.
int frames_of(const std::string& summary, const std::string& chase) {
    int frames = -1;
    if (std::sscanf(summary.c_str(), ("chase " + chase + " stopped: %d frames").c_str(), &frames) != 1) return -1;
    return frames;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t at = 0;
    for (std::size_t nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
        lines.push_back(text.substr(at, nl - at));
    return lines;
}

TEST(ConsoleChase, FigureEightMovesTheNamedFixturesAndNoOthers) {
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    auto server = start_server(0);
    ASSERT_TRUE(server);
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    const ConsoleRun run =
        run_console("--chase figure8 --fixtures 101-102 --seconds 1 --show " + kDemoShow + " --connect " + where);
    ASSERT_EQ(run.status, 0) << run.output;
    const std::vector<std::string> lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 2u) << run.output;
    EXPECT_EQ(lines[0], "chase figure8: 2 fixtures (101-102) in universe 1 at 44 Hz to " + where);
    // 44 frames a second, each a request per fixture; fewer only if this machine stalled it.
    const int frames = frames_of(lines[1], "figure8");
    EXPECT_GT(frames, 0) << lines[1];
    EXPECT_LE(frames, 44) << lines[1];
    EXPECT_EQ(lines[1], "chase figure8 stopped: " + std::to_string(frames) + " frames, " + std::to_string(2 * frames) +
                            " requests, 0 refused (0 illegal data address, 0 illegal data value, 0 illegal function), "
                            "0 reconnects");
    EXPECT_EQ(server->stats().requests, static_cast<std::uint64_t>(2 * frames));

    // 101 (a Spot 60 at 1.1, 8 slots) and 102 (a Profile 1200 at 1.9, 32 slots) were written; no
    // other slot was, and universe 2 never.
    const std::vector<Universe> universes = server->snapshot();
    for (std::size_t s = 40; s < kSlotsPerUniverse; ++s) EXPECT_EQ(universes[0].slots[s], 0) << "1." << s + 1;
    for (std::size_t s = 0; s < kSlotsPerUniverse; ++s) EXPECT_EQ(universes[1].slots[s], 0) << "2." << s + 1;
    EXPECT_EQ(universes[1].updated, Universe{}.updated);

    Stage stage(show->fixture_states);
    follow_network(show->rig, universes, stage);
    const auto now = Stage::Clock::now();
    const std::vector<FixtureState> states = stage.resolve(now);
    for (std::size_t i = 0; i < show->rig.fixtures.size(); ++i) {
        const Fixture& f = show->rig.fixtures[i];
        const FixtureState& look = show->fixture_states[i];
        if (f.number == 101 || f.number == 102) {
            // The last frame is about a quarter period in: pan near the figure's side, 25 degrees out.
            EXPECT_GT(std::abs(states[i].pan_deg - look.pan_deg), 15.0f) << f.number;
            EXPECT_NE(states[i].tilt_deg, look.tilt_deg) << f.number;
            EXPECT_GT(states[i].dimmer, 0.999f) << f.number;
            EXPECT_EQ(states[i].shutter, ShutterMode::open) << f.number;
            EXPECT_EQ(states[i].gobos[0].slot, look.gobos[0].slot) << f.number;  // the rest of its look
            EXPECT_EQ(stage.controller(i, Param::Pan, now), Source::network) << f.number;
        } else if (f.universe == 2) {
            EXPECT_EQ(states[i].pan_deg, look.pan_deg) << f.number;
            EXPECT_EQ(states[i].dimmer, look.dimmer) << f.number;
            EXPECT_EQ(stage.controller(i, Param::Pan, now), std::nullopt) << f.number;
        }
    }
}

TEST(ConsoleChase, BadArgumentsAreOneLine) {
    const std::string rest = " --show " + kDemoShow + " --connect 127.0.0.1:1";
    ConsoleRun run = run_console("--chase figure8 --fixtures '101, 999'" + rest);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: --fixtures: no fixture 999 in the rig\n");
    run = run_console("--chase gobo --fixtures 998-999,101" + rest);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: --fixtures: no fixtures 998-999 in the rig\n");
    run = run_console("--chase gobo --fixtures 101-" + rest);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: --fixtures: \"101-\" is not a list of fixture numbers such as \"101-104, 201\"\n");
    run = run_console("--chase wave --go" + rest);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: console: --chase cannot be combined with --set, --go, --back or --snapshot\n");
    run = run_console("--fixtures 101 --go" + rest);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: console: --fixtures and --seconds need --chase or --play\n");
}

TEST(ConsoleChase, RefusalsAreReportedOnceAndCounted) {
    auto server = start_server(0, 1);  // one universe: fixture 201's writes are past it
    ASSERT_TRUE(server);
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    const ConsoleRun run =
        run_console("--chase color --fixtures 101,201 --seconds 0.5 --show " + kDemoShow + " --connect " + where);
    EXPECT_NE(run.status, 0);
    const std::vector<std::string> lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 3u) << run.output;
    EXPECT_EQ(lines[0], "chase color: 2 fixtures (101, 201) in universes 1, 2 at 44 Hz to " + where);
    EXPECT_EQ(lines[1], "previs: fixture 201 refused: " + where + ": write 8 registers at 512: Illegal data address");
    const int frames = frames_of(lines[2], "color");
    EXPECT_GT(frames, 0) << lines[2];
    const std::string f = std::to_string(frames);
    EXPECT_EQ(lines[2], "chase color stopped: " + f + " frames, " + std::to_string(2 * frames) + " requests, " + f +
                            " refused (" + f +
                            " illegal data address, 0 illegal data value, 0 illegal function), "
                            "0 reconnects");
    EXPECT_EQ(server->stats().refused_address, static_cast<std::uint64_t>(frames));
    EXPECT_EQ(server->snapshot()[0].slots[5], 255);  // 101's dimmer, full: the chase went on
}

TEST(ConsoleChase, ReconnectsWhenTheServerComesBack) {
    auto first = start_server(0);
    ASSERT_TRUE(first);
    const int port = first->port();
    const std::string where = "127.0.0.1:" + std::to_string(port);
    PrevisProcess console("console",
                          {"--chase", "wave", "--fixtures", "101-102", "--seconds", "3", "--show", kDemoShow,
                           "--connect", where},
                          true);
    EXPECT_EQ(console.line(), "chase wave: 2 fixtures (101-102) in universe 1 at 44 Hz to " + where);
    ASSERT_TRUE(eventually([&] { return first->stats().requests >= 10; }));
    first.reset();  // previs goes away
    EXPECT_EQ(console.line(), "previs: " + where + ": connection lost; reconnecting");
    // ... and comes back on the same port (libmodbus listens with SO_REUSEADDR).
    auto second = start_server(port);
    ASSERT_TRUE(second);
    EXPECT_EQ(console.line(), "reconnected to " + where);
    ASSERT_TRUE(eventually([&] { return second->stats().requests >= 10; }));
    EXPECT_NE(second->snapshot()[0].updated, Universe{}.updated);
    const std::string summary = console.line();
    EXPECT_GT(frames_of(summary, "wave"), 10) << summary;
    EXPECT_NE(summary.find(" 0 refused "), std::string::npos) << summary;
    EXPECT_NE(summary.find(", 1 reconnect"), std::string::npos) << summary;
    EXPECT_EQ(console.wait(), 0);
}

TEST(ConsoleChase, WaitsForAServerThatIsNotThereYet) {
    const int port = free_port();
    const std::string where = "127.0.0.1:" + std::to_string(port);
    PrevisProcess console("console",
                          {"--chase", "gobo", "--fixtures", "201", "--seconds", "3", "--show", kDemoShow, "--connect",
                           where},
                          true);
    EXPECT_EQ(console.line(), "chase gobo: 1 fixture (201) in universe 2 at 44 Hz to " + where);
    EXPECT_EQ(console.line(), "waiting for " + where);
    auto server = start_server(port);
    ASSERT_TRUE(server);
    EXPECT_EQ(console.line(), "connected to " + where);
    ASSERT_TRUE(eventually([&] { return server->stats().requests >= 5; }));
    EXPECT_NE(server->snapshot()[1].updated, Universe{}.updated);
    EXPECT_EQ(server->snapshot()[0].updated, Universe{}.updated);
    const std::string summary = console.line();
    EXPECT_GT(frames_of(summary, "gobo"), 0) << summary;
    EXPECT_NE(summary.find(", 0 reconnects"), std::string::npos) << summary;
    EXPECT_EQ(console.wait(), 0);
}

TEST(ConsoleChase, RunsUntilInterrupted) {
    auto server = start_server(0);
    ASSERT_TRUE(server);
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    PrevisProcess console("console", {"--chase", "figure8", "--show", kDemoShow, "--connect", where}, true);
    EXPECT_EQ(console.line(),
              "chase figure8: 27 fixtures (101-107, 111-118, 201-209, 211-212, 301) in universes 1, 2 at 44 Hz to " +
                  where);
    ASSERT_TRUE(eventually([&] { return server->stats().requests >= 27 * 3; }));  // three frames, a request a fixture
    EXPECT_EQ(console.interrupt_and_wait(), 0);
    const std::string summary = console.line();
    EXPECT_GE(frames_of(summary, "figure8"), 3) << summary;
}

}  // namespace
}  // namespace previs::control

namespace previs::control {
namespace {

// The console plays a cue list itself: the fades are computed there and only DMX reaches previs.
TEST(ConsolePlay, SendsTheCuesAsDmx) {
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    const std::filesystem::path cues =
        std::filesystem::temp_directory_path() / ("previs-play-" + std::to_string(::getpid()) + ".json");
    {
        std::ofstream out(cues);
        out << R"({"version": 1, "cues": [
            {"number": "1", "label": "open", "fade": 0, "fixtures": {"101": {"Dimmer": 1, "Gobo1": 2}}},
            {"number": "2", "label": "half", "fade": 0, "fixtures": {"101": {"Dimmer": 0.5}}}]})";
    }
    auto server = start_server(0);
    ASSERT_TRUE(server);
    const std::string where = "127.0.0.1:" + std::to_string(server->port());
    // Cue 2 comes 2 s after cue 1 (complete at once, then a 2 s hold); stop a second later.
    const ConsoleRun run = run_console("--play " + cues.string() + " --fixtures 101 --seconds 3 --show " + kDemoShow +
                                       " --connect " + where);
    std::filesystem::remove(cues);
    ASSERT_EQ(run.status, 0) << run.output;
    const std::vector<std::string> lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 4u) << run.output;
    EXPECT_EQ(lines[0], "play " + cues.filename().string() + ": 1 fixture (101) in universe 1 at 44 Hz to " + where);
    EXPECT_EQ(lines[1], "cue 1 open");
    EXPECT_EQ(lines[2], "cue 2 half");

    const std::vector<Universe> universes = server->snapshot();
    for (std::size_t s = 8; s < kSlotsPerUniverse; ++s) EXPECT_EQ(universes[0].slots[s], 0) << "1." << s + 1;
    Stage stage(show->fixture_states);
    follow_network(show->rig, universes, stage);
    const auto now = Stage::Clock::now();
    const auto i = fixtures_numbered(show->rig, {101}).front();
    const FixtureState s = stage.resolve(i, now);
    EXPECT_NEAR(s.dimmer, 0.5f, 0.01f);  // within a DMX step, through the dimmer curve and back
    EXPECT_EQ(s.gobos[0].slot, 2);       // tracked from cue 1
}

}  // namespace
}  // namespace previs::control

namespace previs::control {
namespace {

// The GO and RELEASE coils play the show's cue list in `previs serve`.
TEST(Serve, CoilsPlayTheCueList) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("previs-serve-cues-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    // One cue that puts every moving head out at once.
    std::string fixtures;
    for (const Fixture& f : show->rig.fixtures)
        fixtures += (fixtures.empty() ? "" : ", ") + ("\"" + std::to_string(f.number) + "\": {\"Dimmer\": 0}");
    {
        std::ofstream out(dir / "cues.json");
        out << R"({"version": 1, "cues": [{"number": "1", "label": "out", "fade": 0, "fixtures": {)" << fixtures
            << "}}]}";
    }
    PrevisProcess serve("serve", {kDemoShow, "--listen", "127.0.0.1:0", "--cues", (dir / "cues.json").string(),
                                  "--snapshots", dir.string(), "--size", "160x90"});
    const std::string listening = serve.line();
    ASSERT_EQ(listening.rfind("listening on 127.0.0.1:", 0), 0u) << listening;
    auto client = Client::connect("127.0.0.1", std::stoi(listening.substr(listening.rfind(':') + 1)), 5000);
    ASSERT_TRUE(client) << client.error().message;
    const auto press = [&](Coil coil) {
        EXPECT_TRUE(client->press(coil));
        return serve.line();
    };
    const std::string before = press(Coil::snapshot);
    EXPECT_EQ(press(Coil::go), "go: cue 1");
    const std::string out = press(Coil::snapshot);
    EXPECT_EQ(press(Coil::release), "release");
    const std::string released = press(Coil::snapshot);
    ASSERT_EQ(released, (dir / "snapshot-0003.png").string());
    // The heads out: darker; released: the show's own look again (gobo spin moves a little).
    const double lit = mean_level(before), dark = mean_level(out), back = mean_level(released);
    EXPECT_LT(dark, lit - 0.005) << "before " << lit << ", out " << dark;
    EXPECT_NEAR(back, lit, 0.25 * (lit - dark)) << "before " << lit << ", out " << dark << ", released " << back;
    EXPECT_EQ(serve.interrupt_and_wait(), 0);
    std::filesystem::remove_all(dir);
}

// The 8-bit pixels of a PNG; empty if it cannot be read.
std::vector<std::uint8_t> pixels_of(const std::filesystem::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) return {};
    return pixels;
}

// `serve` and `stills` draw through the same frame step: a cue whose look does not change with
// time (the heads whose show look spins, shakes or strobes dark, the others lit and turned; the
// hazer, which neither lights nor turns, left at its look) gives in serve, once its heads have got
// there at their speeds, exactly the picture of its still.
TEST(Serve, ASnapshotOnceTheHeadsHaveArrivedIsTheCuesStill) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("previs-serve-still-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "stills");
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    std::string fixtures;
    for (std::size_t i = 0; i < show->rig.fixtures.size(); ++i) {
        if (show->rig.types[show->rig.fixtures[i].type].haze_percent > 0.0f) continue;
        const FixtureState& s = show->fixture_states[i];
        const bool timed = s.gobos[0].spin_rpm != 0 || s.gobos[1].spin_rpm != 0 || s.gobos[0].shake_hz != 0 ||
                           s.gobos[1].shake_hz != 0 || s.prism_spin_rpm != 0 || s.shutter == ShutterMode::strobe;
        const float pan = s.pan_deg + (s.pan_deg > 0 ? -15.0f : 15.0f);
        fixtures += (fixtures.empty() ? "" : ", ") + ("\"" + std::to_string(show->rig.fixtures[i].number) + "\": ") +
                    (timed ? std::string(R"({"Dimmer": 0})") : R"({"Dimmer": 1, "Pan": )" + std::to_string(pan) + "}");
    }
    {
        std::ofstream out(dir / "cues.json");
        out << R"({"version": 1, "cues": [{"number": "1", "fade": 0, "fixtures": {)" << fixtures << "}}]}";
    }
    const std::string camera = show->venue.cameras.front().name;
    // A GL context, checked without leaks as PrevisProcess does for `serve`.
    const std::string stills = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 " + std::string(PREVIS_BINARY) +
                               " stills " + kDemoShow + " --cue-file " + (dir / "cues.json").string() + " --camera " +
                               camera + " --size 160x90 --out " + (dir / "stills").string() + " > /dev/null";
    ASSERT_EQ(std::system(stills.c_str()), 0) << stills;
    const std::vector<std::uint8_t> still = pixels_of(dir / "stills" / ("cue-1-" + camera + ".png"));
    ASSERT_FALSE(still.empty());

    PrevisProcess serve("serve", {kDemoShow, "--listen", "127.0.0.1:0", "--cues", (dir / "cues.json").string(),
                                  "--snapshots", dir.string(), "--size", "160x90"});
    const std::string listening = serve.line();
    ASSERT_EQ(listening.rfind("listening on 127.0.0.1:", 0), 0u) << listening;
    auto client = Client::connect("127.0.0.1", std::stoi(listening.substr(listening.rfind(':') + 1)), 5000);
    ASSERT_TRUE(client) << client.error().message;
    const auto snapshot = [&] {
        EXPECT_TRUE(client->press(Coil::snapshot));
        return pixels_of(serve.line());
    };
    EXPECT_NE(snapshot(), still);  // the show's own look: the cue changes the picture
    ASSERT_TRUE(client->press(Coil::go));
    ASSERT_EQ(serve.line(), "go: cue 1");
    // The heads turn 15 degrees at their speeds: snapshots until one shows them there.
    bool same = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!same && std::chrono::steady_clock::now() < deadline) same = snapshot() == still;
    EXPECT_TRUE(same) << "no snapshot of serve equals the still of cue 1";
    EXPECT_EQ(serve.interrupt_and_wait(), 0);
    std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Art-Net and sACN: `previs serve` following them, `previs console --protocol artnet|sacn`

// A console's UDP socket; multicast goes out on loopback.
struct UdpConsole {
    int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    UdpConsole() {
        in_addr loopback{htonl(INADDR_LOOPBACK)};
        ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
    }
    ~UdpConsole() { ::close(fd); }
    void send(const std::vector<std::uint8_t>& packet, std::uint32_t to, int port) const {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<std::uint16_t>(port));
        address.sin_addr.s_addr = htonl(to);
        ::sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&address), sizeof address);
    }
};

// Every fixture of `universe` at its channels' defaults with the dimmer at `value`.
std::vector<std::uint8_t> dimmers_at(const Show& show, int universe, std::uint8_t value) {
    std::vector<std::uint8_t> slots(kSlotsPerUniverse, 0);
    for (const Fixture& f : show.rig.fixtures) {
        if (f.universe != universe) continue;
        const DmxMode* mode = show.rig.types[f.type].find_mode(f.mode);
        for (const DmxChannel& c : mode->channels) {
            const std::uint32_t v =
                c.attribute == Attribute::Dimmer ? (c.fine ? value * 257u : value) : c.default_value;
            const std::size_t at = static_cast<std::size_t>(f.address - 1);
            if (c.fine) {
                slots[at + static_cast<std::size_t>(c.coarse)] = static_cast<std::uint8_t>(v >> 8);
                slots[at + static_cast<std::size_t>(*c.fine)] = static_cast<std::uint8_t>(v & 0xFF);
            } else {
                slots[at + static_cast<std::size_t>(c.coarse)] = static_cast<std::uint8_t>(v);
            }
        }
    }
    return slots;
}

// Universe 1 over Art-Net (port-address 0:0:0), universe 2 over sACN multicast; the SNAPSHOT coil
// pressed over Modbus once two frames have begun after the packets went out.
TEST(Serve, ArtNetAndSacnMoveTheStage) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("previs-serve-dmx-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    PrevisProcess serve("serve", {kDemoShow, "--listen", "127.0.0.1:0", "--artnet", "0:0:0=1", "--sacn", "2",
                                  "--snapshots", dir.string(), "--size", "160x90"});
    const std::string listening = serve.line();
    ASSERT_EQ(listening.rfind("listening on 127.0.0.1:", 0), 0u) << listening;
    EXPECT_EQ(serve.line(), "listening for Art-Net on 127.0.0.1:6454 (0:0:0=1), sACN on 127.0.0.1:5568 (2)");
    auto client = Client::connect("127.0.0.1", std::stoi(listening.substr(listening.rfind(':') + 1)), 5000);
    ASSERT_TRUE(client) << client.error().message;
    const UdpConsole console;
    std::uint8_t sequence = 0;
    const auto dimmers_and_snapshot = [&](std::uint8_t value) {
        console.send(art_dmx({0, 0, 0}, 0, dimmers_at(*show, 1, value)), INADDR_LOOPBACK, kArtNetPort);
        SacnData data;
        data.source_name = "test console";
        data.universe = 2;
        data.sequence = ++sequence;
        data.slots = dimmers_at(*show, 2, value);
        console.send(sacn_packet(data), sacn_multicast_group(2), kSacnPort);
        const auto frames = [&] { return (*client->read_input_registers(0, 1))[0]; };
        const int first = frames();
        EXPECT_TRUE(eventually([&] { return frames() >= first + 2; }));
        EXPECT_TRUE(client->press(Coil::snapshot));
        return serve.line();
    };
    const std::string bright = dimmers_and_snapshot(255);
    EXPECT_EQ(bright, (dir / "snapshot-0001.png").string());
    const std::string dark = dimmers_and_snapshot(0);
    EXPECT_EQ(dark, (dir / "snapshot-0002.png").string());
    EXPECT_GT(mean_level(bright), mean_level(dark) + 0.005);
    EXPECT_EQ(serve.interrupt_and_wait(), 0);
    std::filesystem::remove_all(dir);
}

TEST(Serve, TheShowsDmxInputAndTheCommandLineAddUp) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("previs-serve-map-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "show.json") << R"({"venue": ")" PREVIS_SOURCE_DIR R"(/venues/demo/venue.json",
        "dmx_input": {"sacn": [2, 4]}})";
    PrevisProcess serve("serve",
                        {(dir / "show.json").string(), "--listen", "127.0.0.1:0", "--sacn", "1-2", "--size", "160x90"});
    EXPECT_EQ(serve.line().rfind("listening on 127.0.0.1:", 0), 0u);
    // Only sACN: Serve.ArtNetAndSacnMoveTheStage, perhaps running beside this, has Art-Net's port.
    EXPECT_EQ(serve.line(), "listening for sACN on 127.0.0.1:5568 (1-2, 4)");
    EXPECT_EQ(serve.interrupt_and_wait(), 0);
    PrevisProcess bad("serve", {(dir / "show.json").string(), "--listen", "127.0.0.1:0", "--artnet", "0:0:16=1"}, true);
    EXPECT_EQ(bad.line(), "previs: --artnet: \"0:0:16=1\": universe 16 is not 0..15");
    EXPECT_NE(bad.wait(), 0);
    std::filesystem::remove_all(dir);
}

TEST(ConsoleDmx, SacnChaseReachesTheInputAndEndsItsStream) {
    const auto input = test::start_input({.artnet = {}, .sacn = {1, 2}});
    ASSERT_TRUE(input);
    const std::string where = "127.0.0.1:" + std::to_string(input->sacn_port());
    const ConsoleRun run = run_console(
        "--protocol sacn --priority 150 --source-name 'desk A' --chase wave "
        "--fixtures 101-102 --seconds 0.5 --show " +
        kDemoShow + " --connect " + where);
    ASSERT_EQ(run.status, 0) << run.output;
    const std::vector<std::string> lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 2u) << run.output;
    EXPECT_EQ(lines[0], "chase wave: 2 fixtures (101-102) in universe 1 at 44 Hz over sACN to " + where);
    const int frames = frames_of(lines[1], "wave");
    EXPECT_GT(frames, 0) << lines[1];
    EXPECT_LE(frames, 22) << lines[1];
    EXPECT_EQ(lines[1], "chase wave stopped: " + std::to_string(frames) + " frames, " + std::to_string(frames + 3) +
                            " packets over sACN, 0 failed");
    ASSERT_TRUE(eventually([&] { return input->stats().terminated == 1; }));
    EXPECT_EQ(input->stats().applied, static_cast<std::uint64_t>(frames));
    EXPECT_EQ(input->snapshot()[0].priority, 150);
    EXPECT_EQ(input->snapshot()[1].updated, Universe{}.updated);  // universe 2 holds no fixture chased
    EXPECT_TRUE(input->sources().empty());                        // the stream ended: dropped at once
}

TEST(ConsoleDmx, ArtNetFigureEightMovesTheFixture) {
    auto show = io::load_show(kDemoShow);
    ASSERT_TRUE(show) << show.error().message;
    const auto input = test::start_input({.artnet = {{{0, 0, 0}, 1}}, .sacn = {}});
    ASSERT_TRUE(input);
    const std::string where = "127.0.0.1:" + std::to_string(input->artnet_port());
    const ConsoleRun run = run_console("--protocol artnet --chase figure8 --fixtures 101 --seconds 1 --show " +
                                       kDemoShow + " --connect " + where);
    ASSERT_EQ(run.status, 0) << run.output;
    const std::vector<std::string> lines = lines_of(run.output);
    ASSERT_EQ(lines.size(), 2u) << run.output;
    EXPECT_EQ(lines[0],
              "chase figure8: 1 fixture (101) in universe 1 at 44 Hz over Art-Net to port-address 0:0:0 at " + where);
    const int frames = frames_of(lines[1], "figure8");
    ASSERT_TRUE(eventually([&] { return input->stats().applied == static_cast<std::uint64_t>(frames); }));
    Stage stage(show->fixture_states);
    follow_network(show->rig, input->snapshot(), stage);
    const std::vector<FixtureState> states = stage.resolve(Stage::Clock::now());
    for (std::size_t i = 0; i < show->rig.fixtures.size(); ++i) {
        const Fixture& f = show->rig.fixtures[i];
        if (f.universe != 1) continue;
        if (f.number == 101) EXPECT_GT(std::abs(states[i].pan_deg - show->fixture_states[i].pan_deg), 15.0f);
        else  // the rest of the universe went out at the show's look
            EXPECT_NEAR(states[i].pan_deg, show->fixture_states[i].pan_deg, 0.5f) << f.number;
    }
}

TEST(ConsoleDmx, ModbusOnlyOptionsAreRefused) {
    ConsoleRun run = run_console("--protocol sacn --set 1.1=1");
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output,
              "previs: console --protocol sacn: give --chase or --play (--set, --go, --back and "
              "--snapshot are Modbus's)\n");
    run = run_console("--protocol artnet --chase wave --go --show " + kDemoShow);
    EXPECT_NE(run.status, 0);
    EXPECT_EQ(run.output, "previs: console --protocol artnet: --set, --go, --back and --snapshot are Modbus's\n");
    run = run_console("--protocol dmx --chase wave");
    EXPECT_NE(run.status, 0);
}

}  // namespace
}  // namespace previs::control
