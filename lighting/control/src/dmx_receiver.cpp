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

DmxReceiver::DmxReceiver(UniverseMap map, std::array<std::uint8_t, 4> own_ip, std::string name,
                         PollReplyLimits poll_limits)
    : map_(std::move(map)), own_ip_(own_ip), name_(std::move(name)), poll_limiter_(poll_limits) {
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
    if (const ArtPoll* poll = std::get_if<ArtPoll>(&*packet)) {
        // Targeted Mode: a range that holds none of previs's Port-Addresses is for other nodes.
        const bool for_previs = std::ranges::any_of(map_.artnet, [&](const ArtNetPort& p) {
            return !poll->target || poll->target->holds(p.address);
        });
        if (!for_previs) ++stats_.polls_for_others;
        else if (!poll_limiter_.allow(ip, now)) ++stats_.poll_replies_dropped;
        else {
            ++stats_.polls;
            replies = poll_replies(poll->target);
        }
        return;
    }
    if (std::holds_alternative<ArtSync>(*packet)) {
        ++stats_.syncs;
        if (!synced_until_.contains(ip) && synced_until_.size() >= kMaxSyncedSenders) {
            // A sender more: the one whose hold ends first is asynchronous again now.
            const auto first = std::ranges::min_element(synced_until_, {}, [](const auto& e) { return e.second; });
            const std::uint32_t released = first->first;
            synced_until_.erase(first);
            release_held(released, now);
        }
        synced_until_[ip] = now + kArtSyncHold;
        release_held(ip, now);  // the frames it held back go out together, in one step of the stage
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
        PendingDmx frame{ip, port, p.universe, dmx->data, now};
        if (!hold) {
            apply_artdmx(frame, now);
            continue;
        }
        const auto same =
            std::ranges::find_if(pending_, [&](const PendingDmx& q) { return q.ip == ip && q.universe == p.universe; });
        if (same != pending_.end()) {
            *same = std::move(frame);  // only the latest frame before the sync counts
            continue;
        }
        // As many held a universe as it has sources; past that the frame held longest makes room,
        // as a source silent longest does (a console syncing at 44 Hz is never the one).
        const auto held_here = [&](const PendingDmx& q) { return q.universe == p.universe; };
        if (static_cast<std::size_t>(std::ranges::count_if(pending_, held_here)) >= kMaxSourcesPerUniverse) {
            auto oldest = pending_.end();
            for (auto q = pending_.begin(); q != pending_.end(); ++q)
                if (held_here(*q) && (oldest == pending_.end() || q->received < oldest->received)) oldest = q;
            pending_.erase(oldest);
            ++stats_.sources_evicted;
        }
        pending_.push_back(std::move(frame));
    }
    if (!mapped) ++stats_.not_mapped;
}

void DmxReceiver::apply_artdmx(const PendingDmx& dmx, Clock::time_point now) {
    Source* s = source(dmx.universe, Protocol::artnet, ip_text(dmx.ip), kSacnDefaultPriority, now);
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
    Source* s = source(data->universe, Protocol::sacn, cid, data->priority, now);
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

DmxReceiver::Source* DmxReceiver::source(int universe, Protocol protocol, const std::string& id, int priority,
                                         Clock::time_point now) {
    std::vector<Source>& list = sources_[universe];
    for (Source& s : list)
        if (s.protocol == protocol && s.id == id) return &s;
    if (list.size() >= kMaxSourcesPerUniverse)  // room first from those past their timeout
        stats_.timed_out += std::erase_if(list, [&](const Source& s) { return !s.frame.live(now); });
    if (list.size() >= kMaxSourcesPerUniverse) {
        // Full: the lowest priority goes, of those the one silent longest, unless all are above the
        // newcomer's (it would lose the merge to any of them). So a higher priority always gets in,
        // a priority-0 source never holds a slot against a positive one, and at equal priority
        // (Art-Net's 100 among them) a newcomer is never locked out; a source sending often is
        // never the one silent longest.
        const auto lowest = std::ranges::min_element(list, {}, [](const Source& s) {
            return std::pair(s.frame.priority, s.frame.received);
        });
        if (lowest->frame.priority > priority) {
            ++stats_.sources_refused;
            return nullptr;
        }
        list.erase(lowest);
        ++stats_.sources_evicted;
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
        release_held(ip, now);
    }
}

void DmxReceiver::release_held(std::uint32_t ip, Clock::time_point now) {
    std::vector<PendingDmx> held;
    std::erase_if(pending_, [&](PendingDmx& p) {
        if (p.ip != ip) return false;
        held.push_back(std::move(p));
        return true;
    });
    for (const PendingDmx& p : held) apply_artdmx(p, now);
}

std::vector<SourceInfo> DmxReceiver::sources() const {
    std::vector<SourceInfo> all;
    for (const auto& [universe, list] : sources_)
        for (const Source& s : list) all.push_back(s.info);
    return all;
}

std::vector<std::vector<std::uint8_t>> DmxReceiver::poll_replies(const std::optional<PortAddressRange>& target) const {
    // One reply per net and sub-net, at most 4 ports each (Art-Net 4's bind index); a targeted
    // poll's only for the ports in its range.
    std::map<std::pair<int, int>, std::vector<const ArtNetPort*>> groups;
    std::set<std::uint16_t> seen;
    for (const ArtNetPort& p : map_.artnet)
        if ((!target || target->holds(p.address)) && seen.insert(p.address.value()).second)
            groups[{p.address.net, p.address.sub}].push_back(&p);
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
