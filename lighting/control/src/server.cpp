#include "previs/control/server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <list>
#include <mutex>
#include <stop_token>
#include <thread>
#include <utility>

namespace previs::control {

namespace {

// A file descriptor closed on destruction.
class Fd {
public:
    Fd() = default;
    explicit Fd(int fd) : fd_(fd) {}
    Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
    Fd& operator=(Fd&& o) noexcept {
        if (this != &o) {
            reset();
            fd_ = std::exchange(o.fd_, -1);
        }
        return *this;
    }
    ~Fd() { reset(); }
    int get() const { return fd_; }
    void reset() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

private:
    int fd_ = -1;
};

struct ModbusFree {
    void operator()(modbus_t* ctx) const { modbus_free(ctx); }
};

bool set_nonblocking(int fd) {
    const int flags = ::fcntl(fd, F_GETFL, 0);
    return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

std::string lowercase_first(std::string text) {
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

struct Connection {
    Fd fd;
    std::string peer;               // "A.B.C.D:PORT"
    std::vector<std::uint8_t> in;   // bytes of a frame not yet complete
    std::vector<std::uint8_t> out;  // reply bytes the peer has not taken yet
};

// A peer that does not read its replies is dropped rather than buffered without bound.
constexpr std::size_t kMaxPending = 64 * 1024;

}  // namespace

struct Server::Impl {
    ServerOptions options;
    std::unique_ptr<modbus_t, ModbusFree> ctx;  // owns the listening socket's parameters
    Fd listener;
    Fd wake_read, wake_write;
    int port = 0;

    mutable std::mutex mutex;  // guards the fields below; held only to copy or apply
    std::vector<Universe> universes;
    ServerStats stats;
    Status status;
    std::vector<Coil> presses;

    std::jthread thread;

    void run(std::stop_token stop);
    void accept_all(std::list<Connection>& connections);
    void publish_clients(const std::list<Connection>& connections);
    bool serve(Connection& c);  // false: close it
    static bool flush(Connection& c);
};

Result<std::pair<std::string, int>> parse_endpoint(const std::string& text) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0)
        return fail("\"" + text + "\": expected HOST:PORT, e.g. 127.0.0.1:1502");
    const std::string host = text.substr(0, colon), digits = text.substr(colon + 1);
    int port = 0;
    if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos ||
        (port = std::stoi(digits)) > 65535)
        return fail("\"" + text + "\": port \"" + digits + "\" is not 0..65535");
    in_addr addr{};
    if (::inet_pton(AF_INET, host.c_str(), &addr) != 1)
        return fail("\"" + text + "\": host \"" + host + "\" is not an IPv4 address");
    return std::pair{host, port};
}

Result<ServerOptions> server_options(const std::string& listen, std::span<const std::string> allow,
                                     int universes) {
    const auto endpoint = parse_endpoint(listen);
    if (!endpoint) return fail("--listen: " + endpoint.error().message);
    if (universes < 1 || universes > 128)
        return fail("--universes: " + std::to_string(universes) + " is not 1..128");
    ServerOptions options;
    options.host = endpoint->first;
    options.port = endpoint->second;
    options.universes = universes;
    for (const std::string& text : allow) {
        const auto network = parse_ipv4_network(text);
        if (!network) return fail("--allow: " + network.error().message);
        options.allow.push_back(*network);
    }
    return options;
}

Result<std::unique_ptr<Server>> Server::start(ServerOptions options) {
    const std::string where = options.host + ":" + std::to_string(options.port);
    if (options.universes < 1 || options.universes > 128)
        return fail("universes: " + std::to_string(options.universes) + " is not 1..128");
    in_addr addr{};
    if (::inet_pton(AF_INET, options.host.c_str(), &addr) != 1)
        return fail(where + ": host is not an IPv4 address");
    auto impl = std::make_unique<Impl>();
    impl->ctx.reset(modbus_new_tcp(options.host.c_str(), options.port));
    if (!impl->ctx) return fail(where + ": " + modbus_strerror(errno));
    const int fd = modbus_tcp_listen(impl->ctx.get(), 64);
    if (fd < 0) return fail(where + ": " + lowercase_first(std::strerror(errno)));
    impl->listener = Fd(fd);
    if (!set_nonblocking(fd)) return fail(where + ": " + std::strerror(errno));
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len) != 0)
        return fail(where + ": " + std::strerror(errno));
    impl->port = ntohs(bound.sin_port);
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) return fail(where + ": " + std::strerror(errno));
    impl->wake_read = Fd(pipe_fds[0]);
    impl->wake_write = Fd(pipe_fds[1]);
    set_nonblocking(pipe_fds[0]);
    set_nonblocking(pipe_fds[1]);
    impl->universes.resize(static_cast<std::size_t>(options.universes));
    impl->options = std::move(options);
    Impl* raw = impl.get();
    impl->thread = std::jthread([raw](std::stop_token stop) { raw->run(stop); });
    return std::unique_ptr<Server>(new Server(std::move(impl)));
}

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() {
    impl_->thread.request_stop();
    impl_->thread.join();
}

int Server::port() const { return impl_->port; }
std::string Server::address() const { return impl_->options.host + ":" + std::to_string(impl_->port); }

std::vector<Universe> Server::snapshot() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->universes;
}

ServerStats Server::stats() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->stats;
}

std::vector<Coil> Server::take_presses() {
    std::lock_guard lock(impl_->mutex);
    return std::exchange(impl_->presses, {});
}

void Server::report_frame(std::uint32_t frames_rendered, std::uint32_t last_frame_us) {
    std::lock_guard lock(impl_->mutex);
    impl_->status.frames_rendered = frames_rendered;
    impl_->status.last_frame_us = last_frame_us;
}

void Server::report_snapshot(std::uint32_t number) {
    std::lock_guard lock(impl_->mutex);
    impl_->status.last_snapshot = number;
}

void Server::Impl::run(std::stop_token stop) {
    // Wake poll() when a stop is requested.
    std::stop_callback wake(stop, [this] {
        const char byte = 1;
        [[maybe_unused]] const auto n = ::write(wake_write.get(), &byte, 1);
    });
    std::list<Connection> connections;
    std::vector<pollfd> fds;
    while (!stop.stop_requested()) {
        fds.clear();
        fds.push_back({wake_read.get(), POLLIN, 0});
        fds.push_back({listener.get(), POLLIN, 0});
        for (const Connection& c : connections)
            fds.push_back({c.fd.get(), static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
        if (::poll(fds.data(), fds.size(), -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (fds[0].revents) break;
        if (fds[1].revents & POLLIN) accept_all(connections);
        std::size_t i = 2;
        for (auto it = connections.begin(); it != connections.end() && i < fds.size(); ++i) {
            bool keep = true;
            if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) keep = serve(*it);
            if (keep && (fds[i].revents & POLLOUT)) keep = flush(*it);
            if (keep) {
                ++it;
            } else {
                it = connections.erase(it);
                publish_clients(connections);
            }
        }
    }
    publish_clients({});
}

void Server::Impl::publish_clients(const std::list<Connection>& connections) {
    std::lock_guard lock(mutex);
    stats.clients = static_cast<int>(connections.size());
    stats.peers.clear();
    for (const Connection& c : connections) stats.peers.push_back(c.peer);
}

void Server::Impl::accept_all(std::list<Connection>& connections) {
    for (;;) {
        sockaddr_in peer{};
        socklen_t len = sizeof peer;
        Fd fd(::accept4(listener.get(), reinterpret_cast<sockaddr*>(&peer), &len, SOCK_NONBLOCK | SOCK_CLOEXEC));
        if (fd.get() < 0) return;  // EAGAIN: no more waiting, or a transient error
        if (peer.sin_family != AF_INET || !peer_allowed(options.allow, ntohl(peer.sin_addr.s_addr))) {
            std::lock_guard lock(mutex);
            ++stats.not_allowed;
            continue;  // closed
        }
        if (static_cast<int>(connections.size()) >= options.max_clients) continue;  // closed
        char host[INET_ADDRSTRLEN] = "?";
        ::inet_ntop(AF_INET, &peer.sin_addr, host, sizeof host);
        connections.push_back(Connection{std::move(fd), std::string(host) + ":" + std::to_string(ntohs(peer.sin_port)), {}, {}});
        {
            std::lock_guard lock(mutex);
            ++stats.accepted;
        }
        publish_clients(connections);
    }
}

bool Server::Impl::serve(Connection& c) {
    // One read per wake-up, so that a peer sending without pause cannot starve the others.
    std::uint8_t buffer[4096];
    ssize_t n;
    do n = ::recv(c.fd.get(), buffer, sizeof buffer, 0);
    while (n < 0 && errno == EINTR);
    if (n == 0) return false;  // the peer closed, maybe in the middle of a frame
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK;
    c.in.insert(c.in.end(), buffer, buffer + n);
    std::size_t used = 0;
    for (;;) {
        const std::span<const std::uint8_t> rest(c.in.data() + used, c.in.size() - used);
        const FrameScan scan = scan_frame(rest);
        if (scan.kind == FrameScan::incomplete) break;
        Handled handled;
        if (scan.kind == FrameScan::complete) {
            const auto now = options.clock();
            std::lock_guard lock(mutex);
            Status current = status;
            current.clients = static_cast<std::uint32_t>(stats.clients);
            current.requests = static_cast<std::uint32_t>(stats.requests);
            current.refused = static_cast<std::uint32_t>(stats.refused());
            handled = handle(rest.first(scan.size), universes, current, now);
            if (!handled.malformed) {
                ++stats.requests;
                switch (handled.exception) {
                case Exception::illegal_function: ++stats.refused_function; break;
                case Exception::illegal_address: ++stats.refused_address; break;
                case Exception::illegal_value: ++stats.refused_value; break;
                case Exception::none: break;
                }
                for (int coil = 0; coil < kCoilCount; ++coil)
                    for (int k = 0; k < handled.presses[coil]; ++k) {
                        ++stats.presses[coil];
                        presses.push_back(static_cast<Coil>(coil));
                    }
            }
        }
        if (scan.kind == FrameScan::malformed || handled.malformed) {
            std::lock_guard lock(mutex);
            ++stats.malformed;
            return false;
        }
        c.out.insert(c.out.end(), handled.reply.begin(), handled.reply.end());
        used += scan.size;
    }
    c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(used));
    return flush(c);
}

bool Server::Impl::flush(Connection& c) {
    while (!c.out.empty()) {
        const ssize_t n = ::send(c.fd.get(), c.out.data(), c.out.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK) break;
            if (errno == EINTR) continue;
            return false;
        }
        c.out.erase(c.out.begin(), c.out.begin() + n);
    }
    return c.out.size() <= kMaxPending;
}

}  // namespace previs::control
