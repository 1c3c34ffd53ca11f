#include "previs/core/text.hpp"
#include "previs/control/dmx_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstring>
#include <random>
#include <set>

#include "fd.hpp"
#include "previs/core/fixture_numbers.hpp"

namespace previs::control {

namespace {

using Clock = SenderClock::Clock;

// E1.31 6.2.6: a source ends a stream with three stream-terminated packets.
constexpr int kTerminatePackets = 3;

int port_of(const DmxDestination& d) {
    if (d.port != 0) return d.port;
    return d.protocol == Protocol::artnet ? kArtNetPort : kSacnPort;
}

// Where universe u's packets go, host byte order.
std::uint32_t address_of(const DmxDestination& d, int universe) {
    if (!d.host.empty()) {
        in_addr a{};
        ::inet_pton(AF_INET, d.host.c_str(), &a);
        return ntohl(a.s_addr);
    }
    return d.protocol == Protocol::sacn ? sacn_multicast_group(universe) : INADDR_LOOPBACK;
}

std::string ip_text(std::uint32_t ip) {
    in_addr a{htonl(ip)};
    char text[INET_ADDRSTRLEN] = "?";
    ::inet_ntop(AF_INET, &a, text, sizeof text);
    return text;
}

}  // namespace

PortAddress artnet_address_of(int universe) { return PortAddress::of(static_cast<std::uint16_t>(universe - 1)); }

std::map<int, std::array<std::uint8_t, kSlotsPerUniverse>> universe_frames(const Rig& rig,
                                                                           std::span<const FixtureState> base,
                                                                           std::span<const std::size_t> fixtures,
                                                                           std::span<const ChaseLook> looks) {
    std::set<int> touched;
    for (const std::size_t i : fixtures) touched.insert(rig.fixtures[i].universe);
    // Every fixture of those universes, at its look where chosen, else at the show's.
    std::vector<std::size_t> all;
    std::vector<ChaseLook> all_looks;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        if (!touched.contains(rig.fixtures[i].universe)) continue;
        const auto chosen = std::ranges::find(fixtures, i);
        all.push_back(i);
        all_looks.push_back(chosen != fixtures.end() ? looks[static_cast<std::size_t>(chosen - fixtures.begin())]
                                                     : ChaseLook{base[i], {}});
    }
    std::map<int, std::array<std::uint8_t, kSlotsPerUniverse>> frames;
    for (const int u : touched) frames[u] = {};
    // The chosen fixtures' writes last: where footprints overlap, the chosen one is what is seen.
    std::vector<FootprintWrite> writes = chase_writes(rig, all, all_looks, kSlotsPerUniverse);
    std::stable_partition(writes.begin(), writes.end(), [&](const FootprintWrite& w) {
        return std::ranges::find(fixtures, w.fixture) == fixtures.end();
    });
    for (const FootprintWrite& w : writes)
        for (std::size_t k = 0; k < w.values.size(); ++k)
            frames[w.universe][static_cast<std::size_t>(w.slot - 1) + k] = static_cast<std::uint8_t>(w.values[k]);
    return frames;
}

DmxSender::DmxSender(const Rig& rig, std::span<const FixtureState> base, SenderStream stream,
                     DmxDestination destination, StreamExtras extras)
    : rig_(rig),
      base_(base),
      stream_(std::move(stream)),
      destination_(std::move(destination)),
      extras_(std::move(extras)) {}

std::string DmxSender::header() const {
    std::vector<int> numbers;
    std::set<int> universes;
    for (const std::size_t i : stream_.fixtures) {
        numbers.push_back(rig_.fixtures[i].number);
        universes.insert(rig_.fixtures[i].universe);
    }
    std::string universe_list, to;
    for (const int u : universes) {
        universe_list += (universe_list.empty() ? "" : ", ") + std::to_string(u);
        if (destination_.protocol == Protocol::artnet)
            to += (to.empty() ? "" : ", ") + port_address_text(artnet_address_of(u));
        else if (destination_.host.empty()) to += (to.empty() ? "" : ", ") + ip_text(sacn_multicast_group(u));
    }
    const std::string port = std::to_string(port_of(destination_));
    if (destination_.protocol == Protocol::artnet)
        to = "port-address" + std::string(universes.size() == 1 ? " " : "es ") + to + " at " +
             (destination_.host.empty() ? "127.0.0.1" : destination_.host) + ":" + port;
    else if (destination_.host.empty()) to += ":" + port + " (multicast on " + destination_.interface + ")";
    else to = destination_.host + ":" + port;
    const std::size_t n = stream_.fixtures.size();
    return stream_.name + ": " + std::to_string(n) + (n == 1 ? " fixture (" : " fixtures (") +
           format_fixture_numbers(numbers) + ") in universe" + (universes.size() == 1 ? " " : "s ") + universe_list +
           " at " + std::to_string(kDmxRefreshHz) + " Hz over " + protocol_name(destination_.protocol) + " to " + to;
}

Result<DmxSenderStats> DmxSender::run(const SenderClock& clock, const std::function<bool()>& stopped,
                                      std::optional<Clock::time_point> start_at) const {
    const Fd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    if (fd.get() < 0) return fail(std::string("socket: ") + std::strerror(errno));
    in_addr out{};
    if (::inet_pton(AF_INET, destination_.interface.c_str(), &out) != 1)
        return fail("--dmx-interface: " + in_quotes(destination_.interface) + " is not an IPv4 address");
    ::setsockopt(fd.get(), IPPROTO_IP, IP_MULTICAST_IF, &out, sizeof out);
    const int on = 1;
    ::setsockopt(fd.get(), SOL_SOCKET, SO_BROADCAST, &on, sizeof on);
    if (!destination_.source.empty()) {
        sockaddr_in from{};
        from.sin_family = AF_INET;
        if (::inet_pton(AF_INET, destination_.source.c_str(), &from.sin_addr) != 1)
            return fail("source " + in_quotes(destination_.source) + " is not an IPv4 address");
        if (::bind(fd.get(), reinterpret_cast<sockaddr*>(&from), sizeof from) != 0)
            return fail("cannot send from " + destination_.source + ": " + std::strerror(errno));
    }
    if (!destination_.host.empty()) {
        in_addr a{};
        if (::inet_pton(AF_INET, destination_.host.c_str(), &a) != 1)
            return fail("--connect: host " + in_quotes(destination_.host) + " is not an IPv4 address");
    }
    Cid cid;
    std::random_device random;  // a CID of its own for each run, as a console power cycle gets one
    for (std::uint8_t& b : cid) b = static_cast<std::uint8_t>(random());
    std::map<int, std::uint8_t> sequence;
    DmxSenderStats stats;
    const int port = port_of(destination_);
    const auto send = [&](int universe, const std::vector<std::uint8_t>& packet) {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(static_cast<std::uint16_t>(port));
        to.sin_addr.s_addr = htonl(address_of(destination_, universe));
        if (::sendto(fd.get(), packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to) ==
            static_cast<ssize_t>(packet.size()))
            ++stats.packets;
        else ++stats.failed;
    };
    const auto packet = [&](int universe, std::span<const std::uint8_t> slots, bool terminated) {
        if (destination_.protocol == Protocol::artnet)
            return art_dmx(artnet_address_of(universe), static_cast<std::uint8_t>(1 + sequence[universe]++ % 255),
                           slots);
        SacnData data;
        data.cid = cid;
        data.source_name = destination_.source_name;
        data.priority = destination_.priority;
        data.sequence = sequence[universe]++;
        data.terminated = terminated;
        data.universe = universe;
        data.slots.assign(slots.begin(), slots.end());
        return sacn_packet(data);
    };

    const RefreshSchedule schedule(start_at.value_or(clock.now()), stream_.duration_s);
    const auto end = schedule.end;
    std::map<int, std::array<std::uint8_t, kSlotsPerUniverse>> last;
    for (long next = 0; !stopped() && schedule.frame_time(next) < end && clock.now() < end;) {
        clock.sleep_until(schedule.frame_time(next));
        if (stopped()) break;
        const double t = schedule.seconds(next);
        last = universe_frames(rig_, base_, stream_.fixtures, stream_.looks(t));
        if (extras_.writes)
            for (const FootprintWrite& w : extras_.writes(t)) {
                assert(w.slot >= 1 && std::size_t(w.slot - 1) + w.values.size() <= kSlotsPerUniverse);
                std::ranges::copy(w.values, last[w.universe].begin() + (w.slot - 1));
            }
        for (const auto& [universe, slots] : last) {
            const std::vector<std::uint8_t> data = packet(universe, slots, false);
            if (extras_.sending) extras_.sending(universe, 1);
            send(universe, data);
        }
        ++stats.frames;
        // Fallen behind by more than a frame: skip, never burst.
        next = std::max(next + 1, schedule.frames_by(clock.now()) - 1);
    }
    if (destination_.protocol == Protocol::sacn)
        for (int k = 0; k < kTerminatePackets; ++k)
            for (const auto& [universe, slots] : last) send(universe, packet(universe, slots, true));
    return stats;
}

std::string DmxSender::summary(const DmxSenderStats& stats) const {
    return stream_.name + " stopped: " + std::to_string(stats.frames) + " frames, " + std::to_string(stats.packets) +
           " packets over " + protocol_name(destination_.protocol) + ", " + std::to_string(stats.failed) + " failed";
}

}  // namespace previs::control
