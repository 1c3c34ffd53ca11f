// `previs bench --network --protocol sacn|artnet`: 64 universes at 44 Hz from two sources over
// loopback into the Art-Net / sACN input while this thread renders the frame of `previs serve`:
// packets per second applied, packets dropped or refused, write -> snapshot latency, and the frame
// time loaded against idle (blocks alternate, so drift affects both alike).
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "failure.hpp"
#include "commands.hpp"
#include "headless.hpp"
#include "percentile.hpp"
#include "previs/control/dmx_sender.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/control/net_input.hpp"

namespace previs::app {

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
    int fd = -1;
    std::uint32_t ip = 0;  // 127.0.0.2, 127.0.0.3: Art-Net tells sources apart by address
    // sent[u][n - 1]: when refresh n of universe u + 1 went out.
    std::vector<std::vector<Clock::time_point>> sent = std::vector<std::vector<Clock::time_point>>(kUniverses);
    std::uint64_t packets = 0;
    std::uint64_t failed = 0;
};


}  // namespace

int run_bench_dmx(const BenchOptions& options) {
    auto headless = open_headless(options.show);
    if (!headless) return failure(headless.error().message);
    const Show& show = headless->show;
    if (show.venue.cameras.empty()) return failure(options.show.string() + ": the show has no camera");
    const bool artnet = options.protocol == "artnet";
    const control::Protocol protocol = artnet ? control::Protocol::artnet : control::Protocol::sacn;

    control::NetInputOptions input_options;
    input_options.artnet_port = 0;  // ephemeral: a bench never collides with a running show
    input_options.sacn_port = 0;
    for (int u = 1; u <= kUniverses; ++u) {
        if (artnet)
            input_options.map.artnet.push_back({control::artnet_address_of(u), u});
        else
            input_options.map.sacn.push_back(u);
    }
    auto started = control::NetInput::start(input_options);
    if (!started) return failure(started.error().message);
    const std::unique_ptr<control::NetInput> input = std::move(*started);
    const int port = artnet ? input->artnet_port() : input->sacn_port();

    // The show's look in every refresh, so the picture (and the cached shadow maps) is the same
    // loaded and idle: the frame times compare the network's cost, not a moving rig's.
    std::vector<std::size_t> all(show.rig.fixtures.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    std::vector<control::ChaseLook> looks;
    for (const FixtureState& s : show.fixture_states) looks.push_back({s, {}});
    auto frames = control::universe_frames(show.rig, show.fixture_states, all, looks);
    std::vector<std::array<std::uint8_t, kSlotsPerUniverse>> look(kUniverses);
    std::vector<bool> marked(kUniverses, true);
    for (const Fixture& f : show.rig.fixtures) {
        const DmxMode* mode = show.rig.types[f.type].find_mode(f.mode);
        if (mode && f.universe >= 1 && f.universe <= kUniverses && f.address - 1 + mode->footprint > kMarkerSlots[0][0])
            marked[static_cast<std::size_t>(f.universe - 1)] = false;
    }
    for (auto& [u, slots] : frames)
        if (u >= 1 && u <= kUniverses) look[static_cast<std::size_t>(u - 1)] = slots;

    std::vector<Source> sources(kSources);
    for (int i = 0; i < kSources; ++i) {
        Source& s = sources[static_cast<std::size_t>(i)];
        s.ip = INADDR_LOOPBACK + 1 + static_cast<std::uint32_t>(i);
        s.fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in from{};
        from.sin_family = AF_INET;
        from.sin_addr.s_addr = htonl(s.ip);
        in_addr loopback{htonl(INADDR_LOOPBACK)};
        ::setsockopt(s.fd, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback);
        if (s.fd < 0 || ::bind(s.fd, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0)
            return failure("source " + std::to_string(i + 1) + ": cannot bind 127.0.0." + std::to_string(2 + i));
    }
    std::array<control::Cid, kSources> cids{};
    for (int i = 0; i < kSources; ++i) cids[static_cast<std::size_t>(i)][15] = static_cast<std::uint8_t>(i + 1);

    std::atomic<bool> sending = false;
    std::mutex log_mutex;  // guards Source::sent
    // One refresh of every universe from one source, numbered `n` (from 1).
    const auto send_refresh = [&](Source& s, int index, std::uint32_t n) {
        for (int u = 1; u <= kUniverses; ++u) {
            auto slots = look[static_cast<std::size_t>(u - 1)];
            if (marked[static_cast<std::size_t>(u - 1)]) {
                slots[kMarkerSlots[index][0]] = static_cast<std::uint8_t>(n >> 8);
                slots[kMarkerSlots[index][1]] = static_cast<std::uint8_t>(n);
            }
            std::vector<std::uint8_t> packet;
            if (artnet) {
                packet = control::art_dmx(control::artnet_address_of(u), static_cast<std::uint8_t>(1 + n % 255), slots);
            } else {
                control::SacnData data;
                data.cid = cids[static_cast<std::size_t>(index)];
                data.source_name = "bench source " + std::to_string(index + 1);
                data.sequence = static_cast<std::uint8_t>(n);
                data.universe = u;
                data.slots.assign(slots.begin(), slots.end());
                packet = control::sacn_packet(data);
            }
            sockaddr_in to{};
            to.sin_family = AF_INET;
            to.sin_port = htons(static_cast<std::uint16_t>(port));
            to.sin_addr.s_addr = htonl(artnet ? INADDR_LOOPBACK : control::sacn_multicast_group(u));
            {
                std::lock_guard lock(log_mutex);  // logged before the send: the receiver may apply it first
                s.sent[static_cast<std::size_t>(u - 1)].push_back(Clock::now());
            }
            if (::sendto(s.fd, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to) ==
                static_cast<ssize_t>(packet.size()))
                ++s.packets;
            else
                ++s.failed;
        }
    };
    // The refresh before the first measured, before any frame: the stage follows the network from
    // the start, so idle frames show the look the loaded ones do.
    std::array<std::uint32_t, kSources> refresh{};
    for (int i = 0; i < kSources; ++i) send_refresh(sources[static_cast<std::size_t>(i)], i, ++refresh[i]);
    std::vector<std::jthread> threads;
    std::atomic<int> busy = 0;  // sources inside a refresh
    for (int i = 0; i < kSources; ++i)
        threads.emplace_back([&, i](std::stop_token stop) {
            Source& s = sources[static_cast<std::size_t>(i)];
            // The sources are not in step: the second starts half a refresh after the first.
            auto next = Clock::now();
            bool was_sending = false;
            while (!stop.stop_requested()) {
                if (!sending) {
                    was_sending = false;
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                    continue;
                }
                if (!was_sending) next = Clock::now() + kRefresh * i / kSources;
                was_sending = true;
                std::this_thread::sleep_until(next);
                ++busy;
                if (sending) send_refresh(s, i, ++refresh[static_cast<std::size_t>(i)]);
                --busy;
                next += kRefresh;
                if (next < Clock::now()) next = Clock::now();  // late: do not catch up in a burst
            }
        });

    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size, .shadows = options.shadows, .bodies = options.bodies};
    FrameStep step(show, control::stage_settings(NetworkOptions{}));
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
    const auto frame = [&] {
        const auto frame_start = Clock::now();
        const std::vector<Universe> universes = input->snapshot();
        const double t = ms(frame_start - start) / 1000.0;
        const Frame stepped = step.step(show, no_cues, {.universes = universes, .time_s = t, .now = frame_start});
        settings.atmosphere = drawn_atmosphere(stepped.atmosphere, options.haze);
        headless->renderer.render(show, stepped.spots, show.venue.cameras[0], settings, target.framebuffer());
        glFinish();
        const auto frame_end = Clock::now();
        spot_count = stepped.spots.size();
        observe(universes);
        return ms(frame_end - frame_start);
    };
    for (int i = 0; i < 3; ++i) frame();  // warm-up: shader compilation, uploads, shadow maps

    std::vector<double> idle, loaded;
    double loaded_s = 0;
    std::uint64_t applied = 0, sent_loaded = 0;
    const auto sent_now = [&] {
        std::uint64_t n = 0;
        for (const Source& s : sources) n += s.packets;
        return n;
    };
    const int blocks = std::min(kMaxBlocks, options.frames);
    const auto run_block = [&](std::vector<double>& samples, int count) {
        const auto block_start = Clock::now();
        for (int i = 0; i < count || Clock::now() - block_start < kMinBlock; ++i) samples.push_back(frame());
    };
    for (int b = 0; b < blocks; ++b) {
        const int count = options.frames * (b + 1) / blocks - options.frames * b / blocks;
        measuring = false;
        run_block(idle, count);
        const std::uint64_t applied_before = input->stats().applied, sent_before = sent_now();
        const auto block_start = Clock::now();
        sending = true;
        frame();  // the first loaded frame: its universes were stamped while idle
        measuring = true;
        run_block(loaded, count);
        sending = false;
        while (busy > 0) std::this_thread::yield();
        const auto block_end = Clock::now();
        // What was sent has been applied, or is lost: the I/O thread drains in well under 100 ms.
        const auto deadline = block_end + std::chrono::milliseconds(200);
        while (input->stats().applied - applied_before < sent_now() - sent_before && Clock::now() < deadline)
            std::this_thread::yield();
        applied += input->stats().applied - applied_before;
        sent_loaded += sent_now() - sent_before;
        loaded_s += std::chrono::duration<double>(block_end - block_start).count();
    }
    threads.clear();
    for (Source& s : sources) ::close(s.fd);
    const control::ReceiverStats stats = input->stats();
    std::ranges::sort(idle);
    std::ranges::sort(loaded);
    std::ranges::sort(latency);
    std::uint64_t failed = 0;
    for (const Source& s : sources) failed += s.failed;
    const std::uint64_t sent_all = sent_now();
    const std::uint64_t dropped = sent_all - std::min(sent_all, stats.datagrams);
    const std::uint64_t refused = stats.malformed + stats.out_of_sequence + stats.not_mapped + stats.sources_refused;

    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), headless->context->platform().c_str());
    std::printf("show: %s, %zu spots, shadows %s, %dx%d, %zu frames idle and %zu loaded in %d alternating blocks\n",
                options.show.string().c_str(), spot_count, options.shadows ? "cached" : "off", options.size.x,
                options.size.y, idle.size(), loaded.size(), blocks);
    std::printf("network: %s, %d sources x %d universes at 44 Hz (%d packets/s sent, equal priority: merged HTP)\n",
                control::protocol_name(protocol), kSources, kUniverses, kSources * kUniverses * kDmxRefreshHz);
    std::printf("packets/s %.0f applied (%llu sent while loaded; in all %llu sent, %llu received, %llu dropped, "
                "%llu refused, %llu failed to send)\n",
                double(applied) / loaded_s, static_cast<unsigned long long>(sent_loaded),
                static_cast<unsigned long long>(sent_all), static_cast<unsigned long long>(stats.datagrams),
                static_cast<unsigned long long>(dropped), static_cast<unsigned long long>(refused),
                static_cast<unsigned long long>(failed));
    if (latency.empty())
        std::printf("latency: no samples (every universe's slots 509-512 are patched)\n");
    else
        std::printf("latency write->snapshot: median %.3f ms, p99 %.3f ms (%zu samples)\n", percentile(latency, 0.5),
                    percentile(latency, 0.99), latency.size());
    std::printf("frame idle: median %.3f ms, p95 %.3f ms\n", percentile(idle, 0.5), percentile(idle, 0.95));
    std::printf("frame loaded: median %.3f ms, p95 %.3f ms\n", percentile(loaded, 0.5), percentile(loaded, 0.95));
    std::printf("loaded/idle %.3f\n", percentile(loaded, 0.5) / percentile(idle, 0.5));
    if (dropped > 0 || refused > 0 || failed > 0)
        return failure(std::to_string(dropped) + " packets dropped, " + std::to_string(refused) + " refused, " +
                       std::to_string(failed) + " not sent");
    return EXIT_SUCCESS;
}

}  // namespace previs::app
