#include "previs/core/text.hpp"
#include "previs/control/dmx_receiver.hpp"

#include <algorithm>
#include <charconv>
#include <set>

namespace previs::control {

namespace {

using Clock = std::chrono::steady_clock;

bool parse_int(std::string_view text, int& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return !text.empty() && ec == std::errc{} && end == text.data() + text.size();
}

std::string ip_text(std::uint32_t ip) {
    return std::to_string(ip >> 24) + "." + std::to_string(ip >> 16 & 0xFF) + "." + std::to_string(ip >> 8 & 0xFF) +
           "." + std::to_string(ip & 0xFF);
}

}  // namespace

const char* protocol_name(Protocol protocol) { return protocol == Protocol::artnet ? "Art-Net" : "sACN"; }

std::string endpoint_text(std::uint32_t ip, std::uint16_t port) { return ip_text(ip) + ":" + std::to_string(port); }

Result<ArtNetPort> parse_artnet_port(const std::string& text) {
    const std::string prefix = "--artnet: " + in_quotes(text) + ": ";
    const auto eq = text.find('=');
    const auto c1 = text.find(':'), c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
    int net = 0, sub = 0, uni = 0, universe = 0;
    const std::string_view t(text);
    if (eq == std::string::npos || c2 == std::string::npos || c2 > eq || !parse_int(t.substr(0, c1), net) ||
        !parse_int(t.substr(c1 + 1, c2 - c1 - 1), sub) || !parse_int(t.substr(c2 + 1, eq - c2 - 1), uni) ||
        !parse_int(t.substr(eq + 1), universe))
        return fail(prefix + "expected NET:SUB:UNI=U, e.g. 0:0:1=1");
    if (net < 0 || net > 127) return fail(prefix + "net " + std::to_string(net) + " is not 0..127");
    if (sub < 0 || sub > 15) return fail(prefix + "sub-net " + std::to_string(sub) + " is not 0..15");
    if (uni < 0 || uni > 15) return fail(prefix + "universe " + std::to_string(uni) + " is not 0..15");
    if (universe < 1 || universe > kMaxNetworkUniverse)
        return fail(prefix + "previs universe " + std::to_string(universe) + " is not 1..128");
    return ArtNetPort{{net, sub, uni}, universe};
}

Result<std::vector<int>> parse_sacn_universes(const std::string& text) {
    const std::string prefix = "--sacn: " + in_quotes(text) + ": ";
    const auto dash = text.find('-');
    int first = 0, last = 0;
    const std::string_view t(text);
    if (dash == std::string::npos ? !parse_int(t, first)
                                  : !parse_int(t.substr(0, dash), first) || !parse_int(t.substr(dash + 1), last))
        return fail(prefix + "expected U or U-V, e.g. 1 or 1-4");
    if (dash == std::string::npos) last = first;
    for (const int u : {first, last})
        if (u < 1 || u > kMaxNetworkUniverse) return fail(prefix + "universe " + std::to_string(u) + " is not 1..128");
    if (last < first) return fail(prefix + "the range ends before it starts");
    std::vector<int> universes;
    for (int u = first; u <= last; ++u) universes.push_back(u);
    return universes;
}

DmxReceiver::DmxReceiver(UniverseMap map, std::array<std::uint8_t, 4> own_ip, std::string name)
    : map_(std::move(map)), own_ip_(own_ip), name_(std::move(name)) {
    int highest = 0;
    for (const ArtNetPort& p : map_.artnet) highest = std::max(highest, p.universe);
    for (const int u : map_.sacn) highest = std::max(highest, u);
    universes_.resize(static_cast<std::size_t>(highest));
}

std::vector<std::vector<std::uint8_t>> DmxReceiver::receive(Protocol protocol, std::span<const std::uint8_t> datagram,
                                                            std::uint32_t from_ip, std::uint16_t from_port,
                                                            Clock::time_point now) {
    ++stats_.datagrams;
    std::vector<std::vector<std::uint8_t>> replies;
    if (protocol == Protocol::artnet) on_artnet(datagram, from_ip, from_port, now, replies);
    else on_sacn(datagram, from_ip, from_port, now);
    return replies;
}

void DmxReceiver::on_artnet(std::span<const std::uint8_t> datagram, std::uint32_t ip, std::uint16_t port,
                            Clock::time_point now, std::vector<std::vector<std::uint8_t>>& replies) {
    const auto packet = parse_artnet(datagram);
    if (!packet) {
        ++stats_.malformed;
        stats_.last_refusal = endpoint_text(ip, port) + ": " + packet.error().message;
        return;
    }
    if (std::holds_alternative<ArtPoll>(*packet)) {
        ++stats_.polls;
        replies = poll_replies();
        return;
    }
    if (std::holds_alternative<ArtSync>(*packet)) {
        ++stats_.syncs;
        synced_until_[ip] = now + kArtSyncHold;
        // The frames this sender held back go out together, in one step of the stage.
        std::vector<PendingDmx> held;
        std::erase_if(pending_, [&](PendingDmx& p) {
            if (p.ip != ip) return false;
            held.push_back(std::move(p));
            return true;
        });
        for (const PendingDmx& p : held) apply_artdmx(p, now);
        return;
    }
    const ArtDmx* dmx = std::get_if<ArtDmx>(&*packet);
    if (!dmx) return;  // another node's ArtPollReply and the like: not for previs
    bool mapped = false;
    const auto synced = synced_until_.find(ip);
    const bool hold = synced != synced_until_.end() && now < synced->second;
    for (const ArtNetPort& p : map_.artnet) {
        if (p.address != dmx->address) continue;
        mapped = true;
        PendingDmx frame{ip, port, p.universe, dmx->data};
        if (!hold) {
            apply_artdmx(frame, now);
            continue;
        }
        const auto same =
            std::ranges::find_if(pending_, [&](const PendingDmx& q) { return q.ip == ip && q.universe == p.universe; });
        if (same != pending_.end()) *same = std::move(frame);  // only the latest frame before the sync counts
        else if (pending_.size() < map_.artnet.size() * kMaxSourcesPerUniverse)  // as many as could be merged
            pending_.push_back(std::move(frame));
        else ++stats_.sources_refused;
    }
    if (!mapped) ++stats_.not_mapped;
}

void DmxReceiver::apply_artdmx(const PendingDmx& dmx, Clock::time_point now) {
    Source* s = source(dmx.universe, Protocol::artnet, ip_text(dmx.ip), now);
    if (!s) return;
    s->info.name = "Art-Net " + ip_text(dmx.ip);
    s->info.address = endpoint_text(dmx.ip, dmx.port);
    s->frame.slots.fill(0);
    std::copy(dmx.data.begin(), dmx.data.end(), s->frame.slots.begin());
    s->frame.priority = kSacnDefaultPriority;
    s->frame.timeout = kArtNetSourceTimeout;
    s->frame.received = now;
    count_packet(*s, now);
    ++stats_.applied;
    remerge(dmx.universe, now);
}

void DmxReceiver::on_sacn(std::span<const std::uint8_t> datagram, std::uint32_t ip, std::uint16_t port,
                          Clock::time_point now) {
    if (is_sacn_extended(datagram)) {
        ++stats_.extended;
        return;
    }
    const auto data = parse_sacn(datagram);
    if (!data) {
        ++stats_.malformed;
        stats_.last_refusal = endpoint_text(ip, port) + ": " + data.error().message;
        return;
    }
    if (std::ranges::find(map_.sacn, data->universe) == map_.sacn.end()) {
        ++stats_.not_mapped;
        return;
    }
    if (data->preview) {
        ++stats_.preview;
        return;
    }
    const std::string cid = cid_text(data->cid);
    std::vector<Source>& list = sources_[data->universe];
    const auto known =
        std::ranges::find_if(list, [&](const Source& s) { return s.protocol == Protocol::sacn && s.id == cid; });
    if (known != list.end() && known->sequence) {
        // E1.31 6.7.2: a packet up to 19 behind the last one is late or duplicated; further back, the
        // source restarted.
        const auto behind = static_cast<std::int8_t>(data->sequence - *known->sequence);
        if (behind <= 0 && behind > -20) {
            ++stats_.out_of_sequence;
            return;
        }
    }
    if (data->terminated) {
        if (known != list.end()) {
            list.erase(known);
            ++stats_.terminated;
            remerge(data->universe, now);
        }
        return;
    }
    if (data->start_code != 0) {
        ++stats_.other_start_code;
        return;
    }
    Source* s = source(data->universe, Protocol::sacn, cid, now);
    if (!s) return;
    s->sequence = data->sequence;
    s->info.name = data->source_name;
    s->info.address = endpoint_text(ip, port);
    s->info.priority = data->priority;
    s->frame.slots.fill(0);
    std::copy(data->slots.begin(), data->slots.end(), s->frame.slots.begin());
    s->frame.priority = data->priority;
    s->frame.timeout = kSacnSourceTimeout;
    s->frame.received = now;
    count_packet(*s, now);
    ++stats_.applied;
    remerge(data->universe, now);
}

DmxReceiver::Source* DmxReceiver::source(int universe, Protocol protocol, const std::string& id,
                                         Clock::time_point now) {
    std::vector<Source>& list = sources_[universe];
    for (Source& s : list)
        if (s.protocol == protocol && s.id == id) return &s;
    if (list.size() >= kMaxSourcesPerUniverse) {
        ++stats_.sources_refused;
        return nullptr;
    }
    Source s{protocol, id, {}, {}, std::nullopt, now, 0};
    s.info.protocol = protocol;
    s.info.universe = universe;
    list.push_back(std::move(s));
    return &list.back();
}

void DmxReceiver::count_packet(Source& s, Clock::time_point now) {
    ++s.info.packets;
    s.info.last = now;
    ++s.window_packets;
    const double elapsed = std::chrono::duration<double>(now - s.window_start).count();
    if (elapsed >= 1.0) {
        s.info.packets_per_s = static_cast<double>(s.window_packets) / elapsed;
        s.window_start = now;
        s.window_packets = 0;
    }
}

void DmxReceiver::remerge(int universe, Clock::time_point now) {
    merging_.clear();  // kept between calls: no allocation per packet at thousands a second
    for (const Source& s : sources_[universe]) merging_.push_back(s.frame);
    const auto merged = merge_sources(merging_, now);
    if (!merged) return;  // no source left: the universe holds, silent, as a silent Modbus universe
    Universe& u = universes_[static_cast<std::size_t>(universe - 1)];
    u.slots = merged->slots;
    u.priority = merged->priority;
    u.updated = now;
}

void DmxReceiver::expire(Clock::time_point now) {
    for (auto& [universe, list] : sources_) {
        const auto dropped = std::erase_if(list, [&](const Source& s) { return !s.frame.live(now); });
        if (dropped == 0) continue;
        stats_.timed_out += dropped;
        remerge(universe, now);
    }
    // A sender that stopped sending ArtSync is asynchronous again: what it held goes out now.
    for (auto it = synced_until_.begin(); it != synced_until_.end();) {
        if (now < it->second) {
            ++it;
            continue;
        }
        const std::uint32_t ip = it->first;
        it = synced_until_.erase(it);
        std::vector<PendingDmx> held;
        std::erase_if(pending_, [&](PendingDmx& p) {
            if (p.ip != ip) return false;
            held.push_back(std::move(p));
            return true;
        });
        for (const PendingDmx& p : held) apply_artdmx(p, now);
    }
}

std::vector<SourceInfo> DmxReceiver::sources() const {
    std::vector<SourceInfo> all;
    for (const auto& [universe, list] : sources_)
        for (const Source& s : list) all.push_back(s.info);
    return all;
}

std::vector<std::vector<std::uint8_t>> DmxReceiver::poll_replies() const {
    // One reply per net and sub-net, at most 4 ports each (Art-Net 4's bind index).
    std::map<std::pair<int, int>, std::vector<const ArtNetPort*>> groups;
    std::set<std::uint16_t> seen;
    for (const ArtNetPort& p : map_.artnet)
        if (seen.insert(p.address.value()).second) groups[{p.address.net, p.address.sub}].push_back(&p);
    std::vector<std::vector<std::uint8_t>> replies;
    std::uint8_t bind_index = 1;
    for (const auto& [net_sub, ports] : groups) {
        for (std::size_t at = 0; at < ports.size(); at += 4) {
            PollReplyInfo info;
            info.ip = own_ip_;
            info.short_name = name_;
            info.net = net_sub.first;
            info.sub = net_sub.second;
            info.bind_index = bind_index++;
            for (std::size_t i = at; i < std::min(at + 4, ports.size()); ++i) {
                info.universes.push_back(ports[i]->address.universe);
                const auto list = sources_.find(ports[i]->universe);
                info.receiving.push_back(
                    list != sources_.end() &&
                    std::ranges::any_of(list->second, [](const Source& s) { return s.protocol == Protocol::artnet; }));
            }
            info.report = "#0001 [" + std::to_string(stats_.polls) + "] previs listening";
            replies.push_back(art_poll_reply(info));
        }
    }
    return replies;
}

}  // namespace previs::control
