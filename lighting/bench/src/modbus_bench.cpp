// `previs bench --network`: the control network's latency and its cost to frames. Console clients
// (control::Sender, the console's own 44 Hz sender) write the universes over loopback while this
// thread renders the frame of `previs serve`.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "bench_show.hpp"
#include "load_blocks.hpp"
#include "previs/bench/bench.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/control/modbus_client.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/control/modbus_sender.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/render/renderer.hpp"

namespace previs::bench {

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kRefresh = std::chrono::microseconds(1'000'000 / kDmxRefreshHz);
constexpr int kMaxRegisters = 123;                                                  // per write request (function 16)
constexpr int kRequests = (kSlotsPerUniverse + kMaxRegisters - 1) / kMaxRegisters;  // per universe
constexpr int kMinUniverses = 8;  // what the issue asks for: 8 universes, whatever the clients
constexpr int kMaxBlocks = 4;     // idle and loaded alternate, so drift affects both alike
// A block lasts at least this long, so that a fast renderer still sees many refreshes per block
// and requests/s is not a count of a handful.
constexpr auto kMinBlock = std::chrono::milliseconds(500);

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// What is sent in one universe. The patched slots hold one fixed look in every refresh (channel
// defaults, dimmer full, shutter open): the picture, and so the renderer's cached shadow maps, is
// the same loaded and idle, and the frame times compare the network's cost, not a moving rig's.
// The free slots carry a counter, so every refresh changes data; two free slots in one request
// carry the refresh's sequence number, the marker the latency is measured by.
struct UniversePlan {
    int universe = 0;  // from 1
    std::array<std::uint16_t, kSlotsPerUniverse> look{};
    std::array<bool, kSlotsPerUniverse> patched{};
    std::optional<std::array<int, 2>> marker;  // slot indices (from 0) of its high and low byte
    int marker_request = -1;
    std::array<int, kRequests> order{};  // requests by first slot / kMaxRegisters; the marker's last
};

UniversePlan plan_universe(const Rig& rig, int universe) {
    UniversePlan plan;
    plan.universe = universe;
    for (const Fixture& f : rig.fixtures) {
        if (f.universe != universe) continue;
        const DmxMode* mode = rig.types[f.type].find_mode(f.mode);
        if (!mode) continue;
        const int base = f.address - 1;
        const auto put = [&](int offset, std::uint32_t value) {
            const int s = base + offset;
            if (s >= 0 && s < kSlotsPerUniverse) plan.look[s] = static_cast<std::uint16_t>(value & 0xFF);
        };
        for (int s = std::max(base, 0); s < std::min(base + mode->footprint, kSlotsPerUniverse); ++s)
            plan.patched[s] = true;
        for (const DmxChannel& channel : mode->channels) {
            std::uint32_t value = channel.default_value;
            if (channel.attribute == Attribute::Dimmer) value = channel.max_value();
            if (channel.attribute == Attribute::Shutter1) {
                const auto open = std::ranges::find(channel.ranges, RangeKind::open, &DmxRange::kind);
                if (open != channel.ranges.end()) value = open->dmx_from;
            }
            if (channel.fine) {
                put(channel.coarse, value >> 8);
                put(*channel.fine, value);
            } else {
                put(channel.coarse, value);
            }
        }
    }
    // The marker in the last request with two free slots, sent last: a snapshot showing refresh
    // n's marker then holds all of refresh n.
    for (int request = kRequests - 1; request >= 0 && !plan.marker; --request) {
        std::vector<int> free;
        const int end = std::min((request + 1) * kMaxRegisters, kSlotsPerUniverse);
        for (int s = end - 1; s >= request * kMaxRegisters && free.size() < 2; --s)
            if (!plan.patched[s]) free.push_back(s);
        if (free.size() == 2) {
            plan.marker = std::array{free[1], free[0]};
            plan.marker_request = request;
        }
    }
    int k = 0;
    for (int request = 0; request < kRequests; ++request)
        if (request != plan.marker_request) plan.order[k++] = request;
    if (plan.marker) plan.order[k] = plan.marker_request;
    return plan;
}

std::array<std::uint16_t, kSlotsPerUniverse> refresh_values(const UniversePlan& plan, std::uint32_t sequence) {
    std::array<std::uint16_t, kSlotsPerUniverse> values;
    for (int s = 0; s < kSlotsPerUniverse; ++s) values[s] = plan.patched[s] ? plan.look[s] : sequence & 0xFF;
    if (plan.marker) {
        values[(*plan.marker)[0]] = (sequence >> 8) & 0xFF;
        values[(*plan.marker)[1]] = sequence & 0xFF;
    }
    return values;
}

// Request `request` (slots from request * kMaxRegisters + 1) of the universe's `values`.
Result<void> write_request(control::Client& client, int universe, std::span<const std::uint16_t> values, int request) {
    const int first = request * kMaxRegisters;
    return client.write_registers(control::Client::register_of(universe, first + 1),
                                  values.subspan(first, std::min(kMaxRegisters, kSlotsPerUniverse - first)));
}

// The sequence number whose low 16 bits are `low`, nearest `last` (the one seen before): the marker
// wraps every 65536 refreshes (25 minutes at 44 Hz), and this keeps counting through the wrap.
std::int64_t unwrap(std::int64_t last, std::uint16_t low) {
    const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(low - static_cast<std::uint16_t>(last)));
    return last + step;
}

// Refreshes are numbered from here, just short of the marker's wrap, so that every run, the
// shortest test included, crosses it (after 64 refreshes, 1.5 s) and the unwrapping is exercised.
constexpr std::int64_t kFirstRefresh = 65536 - 64;

// When each refresh of one universe sent its marker request: sent[n - kFirstRefresh] for refresh n.
struct SendLog {
    std::mutex mutex;
    std::vector<Clock::time_point> sent;
};

// Whether the write from `slot` on is the universe's marker request.
bool is_marker(const UniversePlan& plan, int slot) {
    return plan.marker && slot == plan.marker_request * kMaxRegisters + 1;
}

struct Console {
    std::vector<std::size_t> universes;   // indices into the plans, which this console alone writes
    Clock::duration offset{};             // consoles are not in step: each starts its refresh here
    std::vector<std::uint32_t> sequence;  // last refresh sent, per universe
    std::vector<double> network_ms;       // write -> in snapshot(), per marker request
    std::string error;                    // its sender's first line: a connection failed or a refusal
};

// One refresh of the console's universes: each universe's requests in its plan's order.
std::vector<control::FootprintWrite> refresh_writes(Console& console, std::span<const UniversePlan> plans) {
    std::vector<control::FootprintWrite> writes;
    for (std::size_t k = 0; k < console.universes.size(); ++k) {
        const UniversePlan& plan = plans[console.universes[k]];
        const auto values = refresh_values(plan, ++console.sequence[k]);
        for (const int request : plan.order) {
            const auto first = values.begin() + request * kMaxRegisters;
            const auto end = values.begin() + std::min((request + 1) * kMaxRegisters, kSlotsPerUniverse);
            writes.push_back({.universe = plan.universe, .slot = request * kMaxRegisters + 1, .values = {first, end}});
        }
    }
    return writes;
}

struct Samples {
    std::vector<double> values;
    void sort() { std::ranges::sort(values); }
    double median() const { return percentile(values, 0.5); }
    double p(double q) const { return percentile(values, q); }
};

}  // namespace

Result<void> run_modbus(const BenchOptions& options) {
    auto opened = open_show(options.show);
    if (!opened) return std::unexpected(opened.error());
    const Show& show = opened->show;
    if (show.camera_count() == 0) return fail(options.show.string() + ": the show has no camera");

    // Each console owns whole universes, round-robin, so that together they send 8 at 44 Hz and
    // every universe has one writer. More consoles than 8 get one universe each.
    const int clients = options.clients;
    const int universe_count = std::max(kMinUniverses, clients);
    control::ServerOptions server_options;
    server_options.port = 0;  // an ephemeral port on loopback: a bench never collides with a running show
    server_options.universes = universe_count;
    auto started = control::Server::start(std::move(server_options));
    if (!started) return std::unexpected(started.error());
    const std::unique_ptr<control::Server> server = std::move(*started);

    std::vector<UniversePlan> plans;
    for (int u = 1; u <= universe_count; ++u) plans.push_back(plan_universe(show.rig, u));
    std::vector<SendLog> logs(plans.size());

    // One refresh of every universe (the one before the first measured), before any frame: the
    // stage follows the network from the start, so idle frames decode and show the same look the
    // loaded ones do (held, as a console that stops sending leaves it).
    {
        auto primer = control::Client::connect("127.0.0.1", server->port());
        if (!primer) return std::unexpected(primer.error());
        for (const UniversePlan& plan : plans) {
            const auto values = refresh_values(plan, static_cast<std::uint32_t>(kFirstRefresh - 1));
            for (int request = 0; request < kRequests; ++request)
                if (auto written = write_request(*primer, plan.universe, values, request); !written) return written;
        }
    }

    std::vector<Console> consoles(static_cast<std::size_t>(clients));
    for (int i = 0; i < clients; ++i) consoles[static_cast<std::size_t>(i)].offset = kRefresh * i / clients;
    for (std::size_t u = 0; u < plans.size(); ++u) {
        Console& c = consoles[u % consoles.size()];
        c.universes.push_back(u);
        c.sequence.push_back(static_cast<std::uint32_t>(kFirstRefresh - 1));
    }
    LoadBlocks blocks;
    // While the render loop runs a loaded block's frames: the latency under load is what is asked
    // for, not that of the refreshes sent while the blocks change over.
    std::atomic<bool> rendering = false;
    const auto run_console = [&](std::stop_token stop, Console& console) {
        const control::StreamExtras extras{
            .writes = [&](double) { return refresh_writes(console, plans); },
            .sending =
                [&](int universe, int slot) {
                    if (!is_marker(plans[static_cast<std::size_t>(universe - 1)], slot)) return;
                    // Logged before the write: a frame may take the marker before the reply is back.
                    SendLog& log = logs[static_cast<std::size_t>(universe - 1)];
                    std::lock_guard lock(log.mutex);
                    log.sent.push_back(Clock::now());
                },
            .accepted =
                [&](int universe, int slot) {
                    if (!is_marker(plans[static_cast<std::size_t>(universe - 1)], slot) || !rendering) return;
                    // The server stamps a universe under the lock snapshot() takes, as it applies the
                    // write. This console is the universe's only writer and its write has been
                    // answered, so the stamp is this request's: the moment it became part of every
                    // snapshot, not rounded up to any polling period.
                    const std::vector<Universe> now = server->snapshot();
                    const auto u = static_cast<std::size_t>(universe - 1);
                    std::lock_guard lock(logs[u].mutex);
                    console.network_ms.push_back(ms(now[u].updated - logs[u].sent.back()));
                }};
        const auto record = [&](const std::string& line) {
            if (console.error.empty()) console.error = line;
        };
        // No fixtures' looks: the extras' whole universes are all it sends.
        control::SenderStream stream{"bench console", {}, [](double) { return std::vector<control::ChaseLook>{}; }};
        const control::Sender sender(show.rig, std::move(stream), "127.0.0.1", server->port(), extras);
        const control::SenderClock clock = blocks.clock(stop);
        const std::function<bool()> closed = blocks.closed(stop);
        std::uint64_t seen = 0;
        while (const auto block_start = blocks.wait(stop, seen)) {
            sender.run(clock, {record, record}, closed, *block_start + console.offset);
            blocks.done();
        }
    };
    // Declared after the server and the consoles: they stop (and join) first.
    std::vector<std::jthread> threads;
    for (Console& c : consoles) threads.emplace_back([&](std::stop_token stop) { run_console(stop, c); });

    // The frame of `previs serve`, timed from its snapshot until the GPU has finished it.
    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size, .shadows = options.shadows, .bodies = options.bodies};
    FrameStep step(show, StageSettings{});  // as `previs serve` by default: silent universes hold
    const CueList no_cues;
    const auto start = Clock::now();
    std::uint32_t frames = 0;
    std::size_t spot_count = 0;
    std::vector<std::int64_t> seen(plans.size(), kFirstRefresh - 1);  // the last refresh in a frame, per universe
    Samples frame_latency;
    std::size_t unmatched = 0;
    // Every refresh since the last frame's is in this frame's snapshot (or overwritten by a later
    // one): from its marker write to this snapshot is how long it took to reach the renderer. Not
    // counted in the first frame after a loaded block: its refreshes waited for the block's end too.
    bool after_block = false;
    const auto observe = [&](const std::vector<Universe>& universes, Clock::time_point taken) {
        for (std::size_t u = 0; u < plans.size(); ++u) {
            if (!plans[u].marker) continue;
            const auto& slots = universes[u].slots;
            const auto [high_slot, low_slot] = *plans[u].marker;
            const auto low = static_cast<std::uint16_t>(slots[high_slot] << 8 | slots[low_slot]);
            const std::int64_t refresh = unwrap(seen[u], low);
            if (refresh <= seen[u]) continue;
            std::lock_guard lock(logs[u].mutex);
            if (refresh - kFirstRefresh >= static_cast<std::int64_t>(logs[u].sent.size())) {
                ++unmatched;  // a marker no console sent: the measurement is broken, not the network
                continue;
            }
            for (std::int64_t n = seen[u] + 1; n <= refresh && !after_block; ++n)
                frame_latency.values.push_back(ms(taken - logs[u].sent[static_cast<std::size_t>(n - kFirstRefresh)]));
            seen[u] = refresh;
        }
    };
    std::optional<Error> undrawn;  // the first frame's error, if it cannot be drawn
    const auto frame = [&] {
        const auto frame_start = Clock::now();
        const std::vector<PlaybackPress> presses =
            control::playback_presses(server->take_presses());  // as `previs serve` does: none here
        const std::vector<Universe> universes = server->snapshot();
        const auto taken = Clock::now();
        const double t = ms(frame_start - start) / 1000.0;
        const Frame stepped =
            step.step(show, no_cues, {.presses = presses, .universes = universes, .time_s = t, .now = frame_start});
        settings.atmosphere = drawn_atmosphere(stepped.atmosphere, options.haze);
        if (auto drawn =
                opened->headless.renderer.render(show, stepped.spots, show.camera(0), settings, target.framebuffer());
            !drawn && !undrawn)
            undrawn = drawn.error();
        glFinish();
        const auto frame_end = Clock::now();
        server->report_frame(
            ++frames, static_cast<std::uint32_t>(
                          std::chrono::duration_cast<std::chrono::microseconds>(frame_end - frame_start).count()));
        spot_count = stepped.spots.size();
        observe(universes, taken);
        after_block = false;
        return ms(frame_end - frame_start);
    };
    for (int i = 0; i < 3; ++i) frame();            // warm-up: shader compilation, uploads, shadow maps
    if (undrawn) return std::unexpected(*undrawn);  // every frame would fail alike

    Samples idle, loaded;
    long long loaded_refreshes = 0;  // refresh periods the loaded blocks lasted
    std::uint64_t requests = 0;
    const control::ServerStats before = server->stats();
    const int block_count = std::min(kMaxBlocks, options.frames);
    const auto run_block = [&](Samples& samples, int count) {
        const auto block_start = Clock::now();
        for (int i = 0; i < count || Clock::now() - block_start < kMinBlock; ++i) samples.values.push_back(frame());
    };
    for (int b = 0; b < block_count; ++b) {
        const int count = options.frames * (b + 1) / block_count - options.frames * b / block_count;
        run_block(idle, count);
        const auto block_start = Clock::now() + kRefresh;  // the consoles connect in the refresh before it
        blocks.open(block_start);
        std::this_thread::sleep_until(block_start);
        const std::uint64_t requests_before = server->stats().requests;
        rendering = true;
        run_block(loaded, count);
        rendering = false;
        // The block ends between two whole refresh periods (consoles start theirs at i/N of one),
        // so that each console sent k refreshes in k periods, and requests/s is not off by the
        // refreshes cut at the block's edges.
        const auto half_step = kRefresh / (2 * clients);
        const long long k = (Clock::now() - block_start + half_step) / kRefresh + 1;
        std::this_thread::sleep_until(block_start + k * kRefresh - half_step);
        blocks.close();  // once every console has finished the refresh it is in: those requests are the block's
        loaded_refreshes += k;
        requests += server->stats().requests - requests_before;
        after_block = true;
    }
    threads.clear();  // stops the consoles before the server goes
    const control::ServerStats after = server->stats();
    for (std::size_t i = 0; i < consoles.size(); ++i)
        if (!consoles[i].error.empty()) return fail("client " + std::to_string(i + 1) + ": " + consoles[i].error);

    Samples network;
    for (const Console& c : consoles)
        network.values.insert(network.values.end(), c.network_ms.begin(), c.network_ms.end());
    for (Samples* s : {&idle, &loaded, &network, &frame_latency}) s->sort();
    const std::uint64_t refused = after.refused() - before.refused();
    std::size_t fixtures = 0;
    for (const Fixture& f : show.rig.fixtures) fixtures += f.universe >= 1 && f.universe <= universe_count;
    const int fewest = universe_count / clients, most = (universe_count + clients - 1) / clients;

    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), opened->headless.context->platform().c_str());
    std::printf(
        "show: %s, %zu spots, shadows %s, haze %g %%, %dx%d, %zu frames idle and %zu loaded in %d alternating "
        "blocks\n",
        options.show.string().c_str(), spot_count, options.shadows ? "cached" : "off",
        double(settings.atmosphere.haze_percent), options.size.x, options.size.y, idle.values.size(),
        loaded.values.size(), block_count);
    std::printf("network: %d client%s x %s universe%s at 44 Hz (%d universes, %d requests per refresh)\n", clients,
                clients == 1 ? "" : "s",
                (fewest == most ? std::to_string(most) : std::to_string(fewest) + "-" + std::to_string(most)).c_str(),
                most == 1 ? "" : "s", universe_count, universe_count * kRequests);
    std::printf("look: %zu patched fixtures at their channel defaults, dimmer full, shutter open, loaded and idle\n",
                fixtures);
    const double loaded_s = std::chrono::duration<double>(kRefresh).count() * double(loaded_refreshes);
    std::printf("requests/s %.0f (refused %llu)\n", double(requests) / loaded_s,
                static_cast<unsigned long long>(refused));
    if (network.values.empty() || frame_latency.values.empty()) {
        std::printf("latency: no samples (no universe has two free slots in one request for the marker)\n");
    } else {
        std::printf("latency write->snapshot: median %.2f ms, p99 %.2f ms (%zu samples)\n", network.median(),
                    network.p(0.99), network.values.size());
        std::printf("latency write->frame snapshot: median %.1f ms, p99 %.1f ms (frame median %.1f ms, %zu samples)\n",
                    frame_latency.median(), frame_latency.p(0.99), loaded.median(), frame_latency.values.size());
    }
    std::printf("frame idle: median %.3f ms, p95 %.3f ms\n", idle.median(), idle.p(0.95));
    std::printf("frame loaded: median %.3f ms, p95 %.3f ms\n", loaded.median(), loaded.p(0.95));
    std::printf("loaded/idle %.3f\n", loaded.median() / idle.median());
    if (unmatched > 0) return fail(std::to_string(unmatched) + " markers in frames matched no write sent");
    if (refused > 0) return fail("the server refused " + std::to_string(refused) + " requests");
    return {};
}

}  // namespace previs::bench
