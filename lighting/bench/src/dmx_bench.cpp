// `previs bench --network --protocol sacn|artnet`: 64 universes at 44 Hz from two sources over
// loopback into the Art-Net / sACN input while this thread renders the frame of `previs serve`:
// packets per second applied, packets dropped or refused, write -> snapshot latency, and the frame
// time loaded against idle (blocks alternate, so drift affects both alike). The sources are
// control::DmxSender, the console's own sender, each sending from an address of its own.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <optional>
#include <vector>

#include "bench_show.hpp"
#include "load_blocks.hpp"
#include "previs/bench/bench.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/control/dmx_sender.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/control/net_input.hpp"
#include "previs/render/renderer.hpp"

namespace previs::bench {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kUniverses = 64;
constexpr int kSources = 2;
constexpr auto kRefresh = std::chrono::microseconds(1'000'000 / kDmxRefreshHz);
constexpr int kMaxBlocks = 4;
constexpr auto kMinBlock = std::chrono::milliseconds(500);
// Each source's marker (its refresh number, 16 bits) in two slots of its own, 0 in the other's,
// so the equal-priority HTP merge shows both. Universes whose slots 509..512 are patched carry none.
constexpr std::array<std::array<int, 2>, kSources> kMarkerSlots{{{508, 509}, {510, 511}}};

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Source {
    std::uint32_t refresh = 0;  // the last sent, from 1
    // sent[u][n - 1]: when refresh n of universe u + 1 went out.
    std::vector<std::vector<Clock::time_point>> sent = std::vector<std::vector<Clock::time_point>>(kUniverses);
    std::uint64_t packets = 0;  // frames' packets; its sender's stats count the sACN stream ends too
    control::DmxSenderStats stats;
    std::string error;
};

}  // namespace

Result<void> run_dmx(const BenchOptions& options) {
    auto opened = open_show(options.show);
    if (!opened) return std::unexpected(opened.error());
    const Show& show = opened->show;
    if (show.camera_count() == 0) return fail(options.show.string() + ": the show has no camera");
    const bool artnet = options.protocol == "artnet";
    const control::Protocol protocol = artnet ? control::Protocol::artnet : control::Protocol::sacn;

    control::NetInputOptions input_options;
    input_options.artnet_port = 0;  // ephemeral: a bench never collides with a running show
    input_options.sacn_port = 0;
    for (int u = 1; u <= kUniverses; ++u) {
        if (artnet) input_options.map.artnet.push_back({control::artnet_address_of(u), u});
        else input_options.map.sacn.push_back(u);
    }
    auto started = control::NetInput::start(input_options);
    if (!started) return std::unexpected(started.error());
    const std::unique_ptr<control::NetInput> input = std::move(*started);
    const int port = artnet ? input->artnet_port() : input->sacn_port();

    // The show's look in every refresh, so the picture (and the cached shadow maps) is the same
    // loaded and idle: the frame times compare the network's cost, not a moving rig's.
    std::vector<std::size_t> sent_fixtures;  // those in the universes sent
    std::vector<control::ChaseLook> looks;
    std::vector<bool> marked(kUniverses, true);
    for (std::size_t i = 0; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        if (f.universe < 1 || f.universe > kUniverses) continue;
        sent_fixtures.push_back(i);
        looks.push_back({show.fixture_states[i], {}});
        const DmxMode* mode = show.rig.types[f.type].find_mode(f.mode);
        if (mode && f.address - 1 + mode->footprint > kMarkerSlots[0][0])
            marked[static_cast<std::size_t>(f.universe - 1)] = false;
    }

    std::vector<Source> sources(kSources);
    std::mutex log_mutex;  // guards Source::sent and Source::packets
    // Source i's sender: from 127.0.0.(2 + i) (Art-Net tells sources apart by address), every
    // universe each refresh, its marker in the marked ones.
    const auto source_sender = [&](int i, double duration_s) {
        Source& s = sources[static_cast<std::size_t>(i)];
        control::DmxDestination to;
        to.protocol = protocol;
        to.port = port;
        to.source = "127.0.0." + std::to_string(2 + i);
        to.source_name = "bench source " + std::to_string(i + 1);
        control::StreamExtras extras;
        extras.writes = [&s, &marked, i](double) {
            const std::uint32_t n = ++s.refresh;
            const int slot = kMarkerSlots[static_cast<std::size_t>(i)][0] + 1;
            std::vector<control::FootprintWrite> markers;
            for (int u = 1; u <= kUniverses; ++u)
                if (marked[static_cast<std::size_t>(u - 1)])
                    markers.push_back({.universe = u,
                                       .slot = slot,
                                       .values = {std::uint16_t(n >> 8 & 0xFF), std::uint16_t(n & 0xFF)}});
            return markers;
        };
        extras.sending = [&s, &log_mutex](int universe, int) {
            std::lock_guard lock(log_mutex);  // logged before the send: the receiver may apply it first
            s.sent[static_cast<std::size_t>(universe - 1)].push_back(Clock::now());
            ++s.packets;
        };
        control::SenderStream stream{"bench source", sent_fixtures, [&](double) { return looks; }, duration_s};
        return control::DmxSender(show.rig, show.fixture_states, std::move(stream), to, extras);
    };
    const auto add = [&](Source& s, const Result<control::DmxSenderStats>& run) {
        if (!run) {
            if (s.error.empty()) s.error = run.error().message;
            return;
        }
        s.stats.frames += run->frames;
        s.stats.packets += run->packets;
        s.stats.failed += run->failed;
    };
    // The refresh before the first measured, before any frame: the stage follows the network from
    // the start, so idle frames show the look the loaded ones do (held after a stream's end).
    for (int i = 0; i < kSources; ++i) {
        Source& s = sources[static_cast<std::size_t>(i)];
        add(s, source_sender(i, 0.5 / kDmxRefreshHz).run(control::SenderClock::steady(), [] { return false; }));
        if (!s.error.empty()) return fail("source " + std::to_string(i + 1) + ": " + s.error);
    }
    LoadBlocks blocks;
    std::vector<std::jthread> threads;
    for (int i = 0; i < kSources; ++i)
        threads.emplace_back([&, i](std::stop_token stop) {
            Source& s = sources[static_cast<std::size_t>(i)];
            const control::DmxSender sender = source_sender(i, 0.0);
            const control::SenderClock clock = blocks.clock(stop);
            const std::function<bool()> closed = blocks.closed(stop);
            std::uint64_t seen = 0;
            while (const auto block_start = blocks.wait(stop, seen)) {
                // The sources are not in step: the second starts half a refresh after the first.
                add(s, sender.run(clock, closed, *block_start + kRefresh * i / kSources));
                blocks.done();
            }
        });

    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size, .shadows = options.shadows, .bodies = options.bodies};
    FrameStep step(show, StageSettings{});  // as `previs serve` by default: silent universes hold
    const CueList no_cues;
    const auto start = Clock::now();
    std::size_t spot_count = 0;
    std::vector<double> latency;
    std::vector<Clock::time_point> last_update(kUniverses);
    bool measuring = false;
    // A universe stamped anew since the last frame: its stamp is when the later of the two
    // sources' packets it shows was applied (one I/O thread applies them in the order sent).
    const auto observe = [&](const std::vector<Universe>& universes) {
        std::lock_guard lock(log_mutex);
        for (std::size_t u = 0; u < universes.size() && u < kUniverses; ++u) {
            if (!marked[u] || universes[u].updated == last_update[u]) continue;
            last_update[u] = universes[u].updated;
            Clock::time_point sent{};
            for (int i = 0; i < kSources; ++i) {
                const auto [high, low] = kMarkerSlots[static_cast<std::size_t>(i)];
                const std::size_t n = static_cast<std::size_t>(universes[u].slots[high] << 8 | universes[u].slots[low]);
                const auto& log = sources[static_cast<std::size_t>(i)].sent[u];
                if (n >= 1 && n <= log.size()) sent = std::max(sent, log[n - 1]);
            }
            if (measuring && sent != Clock::time_point{}) latency.push_back(ms(universes[u].updated - sent));
        }
    };
    std::optional<Error> undrawn;  // the first frame's error, if it cannot be drawn
    const auto frame = [&] {
        const auto frame_start = Clock::now();
        const std::vector<Universe> universes = input->snapshot();
        const double t = ms(frame_start - start) / 1000.0;
        const Frame stepped = step.step(show, no_cues, {.universes = universes, .time_s = t, .now = frame_start});
        settings.atmosphere = drawn_atmosphere(stepped.atmosphere, options.haze);
        if (auto drawn =
                opened->headless.renderer.render(show, stepped.spots, show.camera(0), settings, target.framebuffer());
            !drawn && !undrawn)
            undrawn = drawn.error();
        glFinish();
        const auto frame_end = Clock::now();
        spot_count = stepped.spots.size();
        observe(universes);
        return ms(frame_end - frame_start);
    };
    for (int i = 0; i < 3; ++i) frame();            // warm-up: shader compilation, uploads, shadow maps
    if (undrawn) return std::unexpected(*undrawn);  // every frame would fail alike

    std::vector<double> idle, loaded;
    double loaded_s = 0;
    std::uint64_t applied = 0, sent_loaded = 0;
    const auto sent_now = [&] {
        std::uint64_t n = 0;
        for (const Source& s : sources) n += s.packets;
        return n;
    };
    const int block_count = std::min(kMaxBlocks, options.frames);
    const auto run_block = [&](std::vector<double>& samples, int count) {
        const auto block_start = Clock::now();
        for (int i = 0; i < count || Clock::now() - block_start < kMinBlock; ++i) samples.push_back(frame());
    };
    for (int b = 0; b < block_count; ++b) {
        const int count = options.frames * (b + 1) / block_count - options.frames * b / block_count;
        measuring = false;
        run_block(idle, count);
        const std::uint64_t applied_before = input->stats().applied, sent_before = sent_now();
        const auto block_start = Clock::now();
        blocks.open(block_start);
        frame();  // the first loaded frame: its universes were stamped while idle
        measuring = true;
        run_block(loaded, count);
        const auto block_end = Clock::now();  // the sources stop here, but for the refresh they are in
        blocks.close();
        // What was sent has been applied, or is lost: the I/O thread drains in well under 100 ms.
        const auto deadline = block_end + std::chrono::milliseconds(200);
        while (input->stats().applied - applied_before < sent_now() - sent_before && Clock::now() < deadline)
            std::this_thread::yield();
        applied += input->stats().applied - applied_before;
        sent_loaded += sent_now() - sent_before;
        loaded_s += std::chrono::duration<double>(block_end - block_start).count();
    }
    threads.clear();
    std::uint64_t sent_all = 0, failed = 0;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        if (!sources[i].error.empty()) return fail("source " + std::to_string(i + 1) + ": " + sources[i].error);
        sent_all += sources[i].stats.packets;
        failed += sources[i].stats.failed;
    }
    // The sACN streams' ends, sent as the blocks closed, received too before the counts are read.
    const auto deadline = Clock::now() + std::chrono::milliseconds(200);
    while (input->stats().datagrams < sent_all && Clock::now() < deadline) std::this_thread::yield();
    const control::ReceiverStats stats = input->stats();
    std::ranges::sort(idle);
    std::ranges::sort(loaded);
    std::ranges::sort(latency);
    const std::uint64_t dropped = sent_all - std::min(sent_all, stats.datagrams);
    const std::uint64_t refused = stats.malformed + stats.out_of_sequence + stats.not_mapped + stats.sources_refused;

    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), opened->headless.context->platform().c_str());
    std::printf("show: %s, %zu spots, shadows %s, %dx%d, %zu frames idle and %zu loaded in %d alternating blocks\n",
                options.show.string().c_str(), spot_count, options.shadows ? "cached" : "off", options.size.x,
                options.size.y, idle.size(), loaded.size(), block_count);
    std::printf("network: %s, %d sources x %d universes at 44 Hz (%d packets/s sent, equal priority: merged HTP)\n",
                control::protocol_name(protocol), kSources, kUniverses, kSources * kUniverses * kDmxRefreshHz);
    std::printf(
        "packets/s %.0f applied (%llu sent while loaded; in all %llu sent, %llu received, %llu dropped, "
        "%llu refused, %llu failed to send)\n",
        double(applied) / loaded_s, static_cast<unsigned long long>(sent_loaded),
        static_cast<unsigned long long>(sent_all), static_cast<unsigned long long>(stats.datagrams),
        static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(refused),
        static_cast<unsigned long long>(failed));
    if (latency.empty()) std::printf("latency: no samples (every universe's slots 509-512 are patched)\n");
    else
        std::printf("latency write->snapshot: median %.3f ms, p99 %.3f ms (%zu samples)\n", percentile(latency, 0.5),
                    percentile(latency, 0.99), latency.size());
    std::printf("frame idle: median %.3f ms, p95 %.3f ms\n", percentile(idle, 0.5), percentile(idle, 0.95));
    std::printf("frame loaded: median %.3f ms, p95 %.3f ms\n", percentile(loaded, 0.5), percentile(loaded, 0.95));
    std::printf("loaded/idle %.3f\n", percentile(loaded, 0.5) / percentile(idle, 0.5));
    if (dropped > 0 || refused > 0 || failed > 0)
        return fail(std::to_string(dropped) + " packets dropped, " + std::to_string(refused) + " refused, " +
                    std::to_string(failed) + " not sent");
    return {};
}

}  // namespace previs::bench
