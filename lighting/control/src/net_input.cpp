#include "previs/control/net_input.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <stop_token>
#include <thread>

#include "previs/core/text.hpp"
#include "fd.hpp"

namespace previs::control {

namespace {

using Clock = std::chrono::steady_clock;

// How often the I/O thread wakes without traffic, to drop silent sources (a tenth of E1.31's
// 2.5 s, so a source is gone within 2.6 s).
constexpr int kExpireEveryMs = 100;
// Linux lets one socket join this many multicast groups (net.ipv4.igmp_max_memberships, 20 by
// default); more universes take more sockets on the same port.
constexpr std::size_t kGroupsPerSocket = 20;
// Datagrams read from one socket per wake-up, so that a flood on one protocol cannot starve the other.
constexpr int kBurst = 64;

std::string lowercase_first(std::string text) {
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

// The index of the interface that has `address` (network byte order), 0 when none has.
unsigned interface_index(in_addr address) {
    ifaddrs* list = nullptr;
    if (::getifaddrs(&list) != 0) return 0;
    unsigned index = 0;
    for (const ifaddrs* a = list; a && index == 0; a = a->ifa_next)
        if (a->ifa_addr && a->ifa_addr->sa_family == AF_INET &&
            reinterpret_cast<const sockaddr_in*>(a->ifa_addr)->sin_addr.s_addr == address.s_addr)
            index = ::if_nametoindex(a->ifa_name);
    ::freeifaddrs(list);
    return index;
}

struct Socket {
    Fd fd;
    int port = 0;
};

Result<Socket> open_socket(const std::string& what, int port) {
    const std::string where = what + " 0.0.0.0:" + std::to_string(port);
    Socket s{Fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0)), 0};
    if (s.fd.get() < 0) return fail(where + ": " + lowercase_first(std::strerror(errno)));
    const int on = 1, off = 0;
    // Other Art-Net and sACN programs on this machine (olad, a visualiser) bind the same port.
    ::setsockopt(s.fd.get(), SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    ::setsockopt(s.fd.get(), IPPROTO_IP, IP_PKTINFO, &on, sizeof on);
    // Room for bursts while the I/O thread waits for a core: 64 universes from two consoles are
    // 5,600 datagrams a second. The kernel caps it at net.core.rmem_max.
    const int buffer = 4 << 20;
    ::setsockopt(s.fd.get(), SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    // Only the groups this socket joined, on the interface it joined them on.
    ::setsockopt(s.fd.get(), IPPROTO_IP, IP_MULTICAST_ALL, &off, sizeof off);
    sockaddr_in bind_to{};
    bind_to.sin_family = AF_INET;
    bind_to.sin_port = htons(static_cast<std::uint16_t>(port));
    bind_to.sin_addr.s_addr = htonl(INADDR_ANY);
    if (::bind(s.fd.get(), reinterpret_cast<sockaddr*>(&bind_to), sizeof bind_to) != 0)
        return fail(where + ": " + lowercase_first(std::strerror(errno)));
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    ::getsockname(s.fd.get(), reinterpret_cast<sockaddr*>(&bound), &len);
    s.port = ntohs(bound.sin_port);
    return s;
}

}  // namespace

std::string universe_list_text(std::vector<int> universes) {
    std::ranges::sort(universes);
    std::string text;
    for (std::size_t i = 0; i < universes.size();) {
        std::size_t j = i;
        while (j + 1 < universes.size() && universes[j + 1] <= universes[j] + 1) ++j;
        text += (text.empty() ? "" : ", ") + std::to_string(universes[i]);
        if (universes[j] != universes[i]) text += "-" + std::to_string(universes[j]);
        i = j + 1;
    }
    return text;
}

struct NetInput::Impl {
    NetInputOptions options;
    unsigned ifindex = 0;
    Socket artnet;
    std::vector<Socket> sacn;  // kGroupsPerSocket universes' groups each, all on one port
    Fd wake_read, wake_write;

    mutable std::mutex mutex;  // guards the receiver and the count; held only to apply or copy
    DmxReceiver receiver;
    std::uint64_t other_interface = 0;

    std::jthread thread;

    Impl(NetInputOptions o, std::array<std::uint8_t, 4> ip)
        : options(std::move(o)), receiver(options.map, ip, options.name) {}
    void run(std::stop_token stop);
    void drain(const Socket& socket, Protocol protocol);
};

Result<std::unique_ptr<NetInput>> NetInput::start(NetInputOptions options) {
    in_addr address{};
    if (::inet_pton(AF_INET, options.interface.c_str(), &address) != 1)
        return fail("--dmx-interface: " + in_quotes(options.interface) + " is not an IPv4 address");
    const unsigned ifindex = interface_index(address);
    if (ifindex == 0) return fail("--dmx-interface: no interface has the address " + options.interface);
    const std::uint32_t host = ntohl(address.s_addr);
    auto impl = std::make_unique<Impl>(options, std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(host >> 24),
                                                                            static_cast<std::uint8_t>(host >> 16),
                                                                            static_cast<std::uint8_t>(host >> 8),
                                                                            static_cast<std::uint8_t>(host)});
    impl->ifindex = ifindex;
    if (!options.map.artnet.empty()) {
        auto s = open_socket("Art-Net", options.artnet_port);
        if (!s) return std::unexpected(s.error());
        impl->artnet = std::move(*s);
    }
    for (std::size_t first = 0; first < options.map.sacn.size(); first += kGroupsPerSocket) {
        auto s = open_socket("sACN", impl->sacn.empty() ? options.sacn_port : impl->sacn.front().port);
        if (!s) return std::unexpected(s.error());
        impl->sacn.push_back(std::move(*s));
        const std::size_t last = std::min(first + kGroupsPerSocket, options.map.sacn.size());
        for (std::size_t i = first; i < last; ++i) {
            const int u = options.map.sacn[i];
            ip_mreqn join{};
            join.imr_multiaddr.s_addr = htonl(sacn_multicast_group(u));
            join.imr_address = address;
            join.imr_ifindex = static_cast<int>(ifindex);
            if (::setsockopt(impl->sacn.back().fd.get(), IPPROTO_IP, IP_ADD_MEMBERSHIP, &join, sizeof join) != 0)
                return fail("sACN universe " + std::to_string(u) + ": joining its multicast group on " +
                            options.interface + ": " + lowercase_first(std::strerror(errno)));
        }
    }
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_NONBLOCK | O_CLOEXEC) != 0) return fail(std::string("pipe: ") + std::strerror(errno));
    impl->wake_read = Fd(pipe_fds[0]);
    impl->wake_write = Fd(pipe_fds[1]);
    Impl* raw = impl.get();
    impl->thread = std::jthread([raw](std::stop_token stop) { raw->run(stop); });
    return std::unique_ptr<NetInput>(new NetInput(std::move(impl)));
}

NetInput::NetInput(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

NetInput::~NetInput() {
    impl_->thread.request_stop();
    impl_->thread.join();
}

int NetInput::artnet_port() const { return impl_->artnet.port; }
int NetInput::sacn_port() const { return impl_->sacn.empty() ? 0 : impl_->sacn.front().port; }

std::string NetInput::description() const {
    const UniverseMap& map = impl_->options.map;
    std::string text;
    if (!map.artnet.empty()) {
        text = "Art-Net on " + impl_->options.interface + ":" + std::to_string(artnet_port()) + " (";
        for (std::size_t i = 0; i < map.artnet.size(); ++i)
            text += (i ? ", " : "") + port_address_text(map.artnet[i].address) + "=" +
                    std::to_string(map.artnet[i].universe);
        text += ")";
    }
    if (!map.sacn.empty())
        text += (text.empty() ? "" : ", ") + std::string("sACN on ") + impl_->options.interface + ":" +
                std::to_string(sacn_port()) + " (" + universe_list_text(map.sacn) + ")";
    return text;
}

std::vector<Universe> NetInput::snapshot() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->receiver.universes();
}

std::vector<SourceInfo> NetInput::sources() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->receiver.sources();
}

ReceiverStats NetInput::stats() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->receiver.stats();
}

std::uint64_t NetInput::other_interface() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->other_interface;
}

void NetInput::Impl::run(std::stop_token stop) {
    std::stop_callback wake(stop, [this] {
        const char byte = 1;
        [[maybe_unused]] const auto n = ::write(wake_write.get(), &byte, 1);
    });
    // A negative descriptor is one poll() leaves out: Art-Net when it is off.
    std::vector<pollfd> fds{{wake_read.get(), POLLIN, 0}, {artnet.fd.get(), POLLIN, 0}};
    for (const Socket& s : sacn) fds.push_back({s.fd.get(), POLLIN, 0});
    while (!stop.stop_requested()) {
        if (::poll(fds.data(), fds.size(), kExpireEveryMs) < 0 && errno != EINTR)
            std::this_thread::sleep_for(std::chrono::milliseconds(kExpireEveryMs));
        if (fds[0].revents) break;
        if (fds[1].revents & POLLIN) drain(artnet, Protocol::artnet);
        for (std::size_t i = 0; i < sacn.size(); ++i)
            if (fds[2 + i].revents & POLLIN) drain(sacn[i], Protocol::sacn);
        const auto now = options.clock();
        std::lock_guard lock(mutex);
        receiver.expire(now);
    }
}

void NetInput::Impl::drain(const Socket& socket, Protocol protocol) {
    std::uint8_t buffer[1500];
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(in_pktinfo))];
    for (int n = 0; n < kBurst; ++n) {
        sockaddr_in from{};
        iovec io{buffer, sizeof buffer};
        msghdr message{};
        message.msg_name = &from;
        message.msg_namelen = sizeof from;
        message.msg_iov = &io;
        message.msg_iovlen = 1;
        message.msg_control = control;
        message.msg_controllen = sizeof control;
        const ssize_t size = ::recvmsg(socket.fd.get(), &message, 0);
        if (size < 0) return;  // EAGAIN: no more waiting; else the next wake-up tries again
        unsigned arrived_on = 0;
        for (cmsghdr* c = CMSG_FIRSTHDR(&message); c; c = CMSG_NXTHDR(&message, c))
            if (c->cmsg_level == IPPROTO_IP && c->cmsg_type == IP_PKTINFO)
                arrived_on = static_cast<unsigned>(reinterpret_cast<const in_pktinfo*>(CMSG_DATA(c))->ipi_ifindex);
        const auto now = options.clock();
        std::vector<std::vector<std::uint8_t>> replies;
        {
            std::lock_guard lock(mutex);
            if (arrived_on != ifindex) {
                ++other_interface;
                continue;
            }
            replies = receiver.receive(protocol, std::span(buffer, static_cast<std::size_t>(size)),
                                       ntohl(from.sin_addr.s_addr), ntohs(from.sin_port), now);
        }
        for (const auto& reply : replies)
            ::sendto(socket.fd.get(), reply.data(), reply.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from),
                     sizeof from);
    }
}

}  // namespace previs::control
