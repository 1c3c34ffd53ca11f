#include "previs/core/text.hpp"
#include "previs/control/modbus_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <modbus.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <list>
#include <mutex>
#include <optional>
#include <sstream>
#include <stop_token>
#include <thread>
#include <utility>

#include "fd.hpp"

namespace previs::control {

namespace {

struct ModbusFree {
    void operator()(modbus_t* ctx) const { modbus_free(ctx); }
};

bool set_nonblocking(int fd) {
    const int flags = ::fcntl(fd, F_GETFL, 0);
    return flags >= 0 && ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0;
}

// "0.5", "nan": a number as a message shows it.
std::string number_text(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

std::string lowercase_first(std::string text) {
    if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z') text[0] = static_cast<char>(text[0] - 'A' + 'a');
    return text;
}

using Clock = std::chrono::steady_clock;

struct Connection {
    Fd fd;
    std::string peer;                // "A.B.C.D:PORT"
    Clock::time_point last_request;  // its last complete request (or its accept): how idle it is
    std::vector<std::uint8_t> in;    // bytes of a frame not yet complete
    std::vector<std::uint8_t> out;   // reply bytes the peer has not taken yet
};

// A peer that does not read its replies is dropped rather than buffered without bound.
constexpr std::size_t kMaxPending = 64 * 1024;

// The descriptor kept in reserve for shedding a connection when the process has no other.
Fd open_spare() { return Fd(::open("/dev/null", O_RDONLY | O_CLOEXEC)); }

bool out_of_descriptors(int error) { return error == EMFILE || error == ENFILE || error == ENOBUFS || error == ENOMEM; }

// poll()'s timeout until `due`, rounded up so that it never wakes before; -1: nothing is due.
int poll_timeout(std::optional<Clock::time_point> due, Clock::time_point now) {
    if (!due) return -1;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(*due - now).count();
    return static_cast<int>(std::clamp<decltype(ms)>(ms, 0, INT_MAX));
}

}  // namespace

struct Server::Impl {
    ServerOptions options;
    std::unique_ptr<modbus_t, ModbusFree> ctx;  // owns the listening socket's parameters
    Fd listener;
    Fd wake_read, wake_write;
    Fd spare;                                  // see shed_one()
    Clock::time_point listener_rests_until{};  // see kAcceptBackoff
    int port = 0;

    mutable std::mutex mutex;  // guards the fields below; held only to copy or apply
    std::vector<Universe> universes;
    ServerStats stats;
    Status status;
    std::vector<Coil> presses;
    bool snapshot_pending = false;  // a SNAPSHOT is among `presses`

    std::jthread thread;

    void run(std::stop_token stop);
    // Each returns whether the table changed.
    bool accept_all(std::list<Connection>& connections, Clock::time_point now);
    bool make_room(std::list<Connection>& connections, Clock::time_point now);
    bool close_idle(std::list<Connection>& connections, Clock::time_point now);
    enum class Shed { one, none_waiting, failed };
    Shed shed_one();
    void count(std::uint64_t ServerStats::*counter, std::uint64_t n = 1);
    void publish_clients(const std::list<Connection>& connections);
    bool serve(Connection& c, Clock::time_point now);  // false: close it
    static bool flush(Connection& c);
};

Result<std::pair<std::string, int>> parse_endpoint(const std::string& text) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0)
        return fail(in_quotes(text) + ": expected HOST:PORT, e.g. 127.0.0.1:1502");
    const std::string host = text.substr(0, colon), digits = text.substr(colon + 1);
    int port = 0;
    if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos ||
        (port = std::stoi(digits)) > 65535)
        return fail(in_quotes(text) + ": port " + in_quotes(digits) + " is not 0..65535");
    in_addr addr{};
    if (::inet_pton(AF_INET, host.c_str(), &addr) != 1)
        return fail(in_quotes(text) + ": host " + in_quotes(host) + " is not an IPv4 address");
    return std::pair{host, port};
}

Result<ServerOptions> server_options(const std::string& listen, std::span<const std::string> allow, int universes,
                                     double idle_timeout_s) {
    const auto endpoint = parse_endpoint(listen);
    if (!endpoint) return fail("--listen: " + endpoint.error().message);
    if (universes < 1 || universes > 128) return fail("--universes: " + std::to_string(universes) + " is not 1..128");
    if (!(idle_timeout_s >= 1.0 && idle_timeout_s <= 3600.0))  // NaN too
        return fail("--idle-timeout: " + number_text(idle_timeout_s) + " is not 1..3600 (seconds)");
    ServerOptions options;
    options.host = endpoint->first;
    options.port = endpoint->second;
    options.universes = universes;
    options.idle_timeout = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(idle_timeout_s));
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
    if (options.idle_timeout <= Clock::duration::zero() || options.idle_timeout > std::chrono::hours(24))
        return fail("idle timeout: " + number_text(std::chrono::duration<double>(options.idle_timeout).count()) +
                    " s is not above 0 and at most 24 h");
    in_addr addr{};
    if (::inet_pton(AF_INET, options.host.c_str(), &addr) != 1) return fail(where + ": host is not an IPv4 address");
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
    impl->spare = open_spare();  // without one now, accept_all() tries again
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
std::chrono::steady_clock::duration Server::idle_timeout() const { return impl_->options.idle_timeout; }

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
    impl_->snapshot_pending = false;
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
        // Sleep until a socket is ready or something is due: an idle peer's timeout, the end of
        // the listener's rest (a negative descriptor is one poll() leaves out).
        const Clock::time_point before = options.clock();
        const bool listening = before >= listener_rests_until;
        std::optional<Clock::time_point> due;
        if (!listening) due = listener_rests_until;
        fds.clear();
        fds.push_back({wake_read.get(), POLLIN, 0});
        fds.push_back({listening ? listener.get() : -1, POLLIN, 0});
        for (const Connection& c : connections) {
            fds.push_back({c.fd.get(), static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
            due = std::min(due.value_or(Clock::time_point::max()), c.last_request + options.idle_timeout);
        }
        if (::poll(fds.data(), fds.size(), poll_timeout(due, before)) < 0) {
            // ENOMEM passes; the thread must not end and leave every console unanswered.
            if (errno != EINTR) std::this_thread::sleep_for(kAcceptBackoff);
            continue;
        }
        if (fds[0].revents) break;
        // One time for the whole wake-up: what it closes and accepts is decided at one instant.
        const Clock::time_point now = options.clock();
        bool changed = false;
        std::size_t i = 2;
        for (auto it = connections.begin(); it != connections.end(); ++i) {
            bool keep = true;
            if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) keep = serve(*it, now);
            if (keep && (fds[i].revents & POLLOUT)) keep = flush(*it);
            if (keep) {
                ++it;
            } else {
                it = connections.erase(it);
                changed = true;
            }
        }
        changed |= close_idle(connections, now);
        if (fds[1].revents & POLLIN) changed |= accept_all(connections, now);
        if (changed) publish_clients(connections);
    }
    publish_clients({});
}

void Server::Impl::count(std::uint64_t ServerStats::*counter, std::uint64_t n) {
    std::lock_guard lock(mutex);
    stats.*counter += n;
}

void Server::Impl::publish_clients(const std::list<Connection>& connections) {
    std::lock_guard lock(mutex);
    stats.clients = static_cast<int>(connections.size());
    stats.peers.clear();
    for (const Connection& c : connections) stats.peers.push_back(c.peer);
}

bool Server::Impl::accept_all(std::list<Connection>& connections, Clock::time_point now) {
    if (spare.get() < 0) spare = open_spare();
    bool changed = false;
    for (;;) {
        sockaddr_in peer{};
        socklen_t len = sizeof peer;
        Fd fd(::accept4(listener.get(), reinterpret_cast<sockaddr*>(&peer), &len, SOCK_NONBLOCK | SOCK_CLOEXEC));
        if (fd.get() < 0) {
            if (!out_of_descriptors(errno)) return changed;  // EAGAIN: no more waiting, or a transient error
            switch (shed_one()) {
                case Shed::one: continue;
                case Shed::none_waiting: return changed;
                case Shed::failed: break;
            }
            listener_rests_until = now + kAcceptBackoff;
            count(&ServerStats::accept_backoffs);
            return changed;
        }
        if (peer.sin_family != AF_INET || !peer_allowed(options.allow, ntohl(peer.sin_addr.s_addr))) {
            count(&ServerStats::not_allowed);
            continue;  // closed
        }
        if (static_cast<int>(connections.size()) >= options.max_clients && !make_room(connections, now)) {
            count(&ServerStats::full);
            continue;  // closed
        }
        char host[INET_ADDRSTRLEN] = "?";
        ::inet_ntop(AF_INET, &peer.sin_addr, host, sizeof host);
        connections.push_back(
            Connection{std::move(fd), std::string(host) + ":" + std::to_string(ntohs(peer.sin_port)), now, {}, {}});
        count(&ServerStats::accepted);
        changed = true;
    }
}

// Out of descriptors (accept() says so before it looks for a connection): giving the spare one
// up lets a waiting connection be accepted and closed at once, so that its peer learns and the
// listener stops being readable; then the spare is taken back. Failed: no spare, or another
// thread took the freed descriptor.
Server::Impl::Shed Server::Impl::shed_one() {
    if (spare.get() < 0) return Shed::failed;
    spare.reset();
    Fd fd(::accept4(listener.get(), nullptr, nullptr, SOCK_CLOEXEC));
    const int error = errno;
    const bool shed = fd.get() >= 0;
    fd.reset();  // before the spare, which needs its descriptor
    spare = open_spare();
    if (shed) {
        count(&ServerStats::shed);
        return Shed::one;
    }
    return error == EAGAIN || error == EWOULDBLOCK ? Shed::none_waiting : Shed::failed;
}

bool Server::Impl::make_room(std::list<Connection>& connections, Clock::time_point now) {
    const auto idlest = std::ranges::min_element(connections, {}, &Connection::last_request);
    if (idlest == connections.end() || now - idlest->last_request < kEvictableIdle) return false;
    connections.erase(idlest);
    count(&ServerStats::evicted);
    return true;
}

bool Server::Impl::close_idle(std::list<Connection>& connections, Clock::time_point now) {
    const auto closed =
        std::erase_if(connections, [&](const Connection& c) { return now - c.last_request >= options.idle_timeout; });
    if (closed > 0) count(&ServerStats::idle_closed, closed);
    return closed > 0;
}

bool Server::Impl::serve(Connection& c, Clock::time_point now) {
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
            c.last_request = now;
            const auto stamp = options.clock();  // the moment the write is applied
            std::lock_guard lock(mutex);
            Status current = status;
            current.clients = static_cast<std::uint32_t>(stats.clients);
            current.requests = static_cast<std::uint32_t>(stats.requests);
            current.refused = static_cast<std::uint32_t>(stats.refused());
            current.snapshots_coalesced = static_cast<std::uint32_t>(stats.snapshots_coalesced);
            handled = handle(rest.first(scan.size), universes, current, stamp);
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
                        if (static_cast<Coil>(coil) == Coil::snapshot && std::exchange(snapshot_pending, true)) {
                            ++stats.snapshots_coalesced;
                            continue;
                        }
                        presses.push_back(static_cast<Coil>(coil));
                    }
            }
        }
        if (scan.kind == FrameScan::malformed || handled.malformed) {
            count(&ServerStats::malformed);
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
