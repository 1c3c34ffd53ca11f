// A deterministic mutation fuzzer for the Art-Net and sACN parsers and the receiver behind them:
// a corpus of valid packets (the literal ones of net_packets.hpp and a few built), mutated by a
// seeded PRNG (bit flips, boundary bytes, truncations, extensions, length-field edits, splices,
// inserted and deleted runs), each mutant parsed by both parsers and fed to a DmxReceiver on a
// moving clock. Under the sanitizer build (CI) it finds reads past a datagram, overflows and
// undefined behaviour; in every build it checks that each refusal is one short line of printable
// text, that what is accepted keeps the protocol's bounds and rebuilds to the same fields, and
// that the receiver's tables stay bounded. Bounded by a count, not a time (about a second here):
// PREVIS_FUZZ_ITERATIONS and PREVIS_FUZZ_SEED override the defaults for a longer run by hand; a
// failure names the seed, the iteration and the packet, to be added to the tests as a literal.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "previs/control/artnet.hpp"
#include "previs/control/dmx_receiver.hpp"
#include "previs/control/e131.hpp"
#include "net_packets.hpp"

namespace previs::control {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::uint64_t setting(const char* name, std::uint64_t fallback) {
    const char* text = std::getenv(name);
    return text && *text ? std::strtoull(text, nullptr, 0) : fallback;
}

std::string hex(const Bytes& bytes) {
    static const char digits[] = "0123456789abcdef";
    std::string text;
    for (const std::uint8_t b : bytes) {
        text += digits[b >> 4];
        text += digits[b & 0xF];
    }
    return text;
}

// One line a person reads: printable ASCII, no line break, and short (the packet is never quoted).
std::string bad_message(const std::string& message) {
    if (message.empty()) return "empty";
    if (message.size() > 160) return "longer than 160 characters";
    for (const char c : message)
        if (c < 0x20 || c > 0x7E) return "a byte outside printable ASCII";
    return {};
}

// The message up to its first number: the kinds of refusal the mutants reached.
std::string shape(const std::string& message) { return message.substr(0, message.find_first_of("0123456789")); }

struct FuzzSeed {
    const char* name;
    Protocol protocol;
    Bytes bytes;
};

// Each kind of packet the receiver acts on, at its shortest and its longest.
std::vector<FuzzSeed> fuzz_corpus() {
    Bytes full(512);
    for (std::size_t i = 0; i < full.size(); ++i) full[i] = static_cast<std::uint8_t>(i * 7);
    SacnData stream;
    stream.cid[0] = 0xC1;
    stream.source_name = "fuzz console";
    stream.priority = 150;
    stream.universe = 1;
    stream.slots = full;
    SacnData terminated = stream, preview = stream, one_slot = stream;
    terminated.terminated = true;
    preview.preview = true;
    one_slot.universe = 8;
    one_slot.slots = {255};
    PollReplyInfo reply;
    reply.universes = {0, 1};
    reply.receiving = {true, false};
    const Bytes art_address{'A', 'r', 't', '-', 'N', 'e', 't', 0, 0x00, 0x60, 0x00, 0x0E, 0x00, 0x01};
    return {
        {"ArtDmx", Protocol::artnet, test::kArtDmx},
        {"ArtDmx of 512 slots", Protocol::artnet, art_dmx({0, 0, 1}, 9, full)},
        {"ArtPoll", Protocol::artnet, test::kArtPoll},
        {"targeted ArtPoll", Protocol::artnet, test::kTargetedPollNet1},
        {"ArtSync", Protocol::artnet, test::kArtSync},
        {"ArtPollReply", Protocol::artnet, art_poll_reply(reply)},
        {"ArtAddress (ignored)", Protocol::artnet, art_address},
        {"sACN data", Protocol::sacn, test::sacn_literal()},
        {"sACN of 512 slots", Protocol::sacn, sacn_packet(stream)},
        {"sACN of 1 slot", Protocol::sacn, sacn_packet(one_slot)},
        {"sACN stream terminated", Protocol::sacn, sacn_packet(terminated)},
        {"sACN preview", Protocol::sacn, sacn_packet(preview)},
        {"sACN synchronisation", Protocol::sacn, test::kSacnSync},
    };
}

class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }

    Bytes mutate(Bytes p, Protocol protocol, const std::vector<FuzzSeed>& corpus) {
        const std::size_t edits = 1 + below(4);
        for (std::size_t e = 0; e < edits; ++e) edit(p, corpus);
        if (p.size() > 1500) p.resize(1500);  // an Ethernet datagram, as NetInput reads
        // Half the time the lengths are made right again, so that the mutants get past the length
        // checks into the fields behind them (E1.31 checks three lengths and a count).
        if (below(2) == 0) fix_lengths(p, protocol);
        // A fresh sequence number mostly, or one sACN source's every mutant after the first would
        // be discarded as a duplicate before it reached the merge.
        if (protocol == Protocol::sacn && p.size() > 111 && below(4) != 0) p[111] = static_cast<std::uint8_t>(rng_());
        return p;
    }

private:
    void fix_lengths(Bytes& p, Protocol protocol) {
        if (protocol == Protocol::artnet) {
            if (p.size() > 18) put16(p, 16, (p.size() - 18) & ~std::size_t{1});
            return;
        }
        for (const std::size_t at : {16, 38, 115})
            if (p.size() > at) put16(p, at, 0x7000 | ((p.size() - at) & 0x0FFF));
        if (p.size() > 125) put16(p, 123, p.size() - 125);
    }
    void put16(Bytes& p, std::size_t at, std::size_t value) {
        if (at + 1 >= p.size()) return;
        p[at] = static_cast<std::uint8_t>(value >> 8);
        p[at + 1] = static_cast<std::uint8_t>(value);
    }
    // A length near the one that would be right, or one of the protocols' limits.
    std::size_t near(std::size_t right) {
        static constexpr std::size_t kLimits[] = {0, 1, 2, 126, 511, 512, 513, 514, 0x0FFF, 0xFFFF};
        if (below(3) == 0) return kLimits[below(std::size(kLimits))];
        return right + below(5) - 2;
    }
    void edit(Bytes& p, const std::vector<FuzzSeed>& corpus) {
        static constexpr std::uint8_t kBytes[] = {0x00, 0x01, 0x02, 0x04, 0x08, 0x0E, 0x10, 0x20, 0x40,
                                                  0x50, 0x70, 0x72, 0x7F, 0x80, 0xA1, 0xC8, 0xC9, 0xFF};
        switch (below(9)) {
            case 0:
                if (!p.empty()) p[below(p.size())] ^= static_cast<std::uint8_t>(1u << below(8));
                break;
            case 1:
                if (!p.empty()) p[below(p.size())] = kBytes[below(std::size(kBytes))];
                break;
            case 2: p.resize(below(p.size() + 1)); break;
            case 3:
                for (std::size_t n = 1 + below(64); n > 0; --n) p.push_back(static_cast<std::uint8_t>(rng_()));
                break;
            case 4:  // Art-Net's ArtDmx length (bytes 16-17, after an 18-byte header)
                put16(p, 16, near(p.size() - std::min<std::size_t>(p.size(), 18)));
                break;
            case 5: {  // an E1.31 layer's flags and length, or the DMP property count
                static constexpr std::size_t kAt[] = {16, 38, 115, 123};
                const std::size_t at = kAt[below(std::size(kAt))];
                const std::size_t right = at == 123 ? p.size() - std::min<std::size_t>(p.size(), 125)
                                                    : 0x7000 | (p.size() - std::min(p.size(), at));
                put16(p, at, near(right));
                break;
            }
            case 6: {  // the head of this packet and the tail of another
                const Bytes& other = corpus[below(corpus.size())].bytes;
                const std::size_t cut = below(p.size() + 1), from = below(other.size() + 1);
                p.resize(cut);
                p.insert(p.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
                break;
            }
            case 7: {  // a run inserted
                const std::size_t at = below(p.size() + 1), n = 1 + below(16);
                p.insert(p.begin() + static_cast<std::ptrdiff_t>(at), n, static_cast<std::uint8_t>(rng_()));
                break;
            }
            default: {  // a run deleted
                if (p.empty()) break;
                const std::size_t at = below(p.size()), n = std::min(p.size() - at, 1 + below(16));
                p.erase(p.begin() + static_cast<std::ptrdiff_t>(at), p.begin() + static_cast<std::ptrdiff_t>(at + n));
                break;
            }
        }
    }

    std::mt19937_64 rng_;  // its sequence is the standard's: the same mutants on every machine
};

// What an accepted packet must hold; an empty string when it does.
std::string bad_artnet(const ArtPacket& packet, const Bytes& datagram) {
    if (const ArtDmx* dmx = std::get_if<ArtDmx>(&packet)) {
        if (dmx->data.size() < 2 || dmx->data.size() > 512 || dmx->data.size() % 2 != 0)
            return "ArtDmx of " + std::to_string(dmx->data.size()) + " slots";
        if (kArtDmxHeader + dmx->data.size() > datagram.size()) return "ArtDmx longer than its datagram";
        const auto again = parse_artnet(art_dmx(dmx->address, dmx->sequence, dmx->data));
        const ArtDmx* rebuilt = again ? std::get_if<ArtDmx>(&*again) : nullptr;
        if (!rebuilt || rebuilt->address != dmx->address || rebuilt->sequence != dmx->sequence ||
            rebuilt->data != dmx->data)
            return "ArtDmx rebuilt to other fields";
    }
    if (const ArtPoll* poll = std::get_if<ArtPoll>(&packet))
        if (poll->target && (datagram.size() < 18 || !(poll->flags & kArtPollTargeted)))
            return "a target read from a short or untargeted ArtPoll";
    return {};
}

std::string bad_sacn(const SacnData& data) {
    if (data.slots.size() > 512) return std::to_string(data.slots.size()) + " slots";
    if (data.priority < 0 || data.priority > kSacnMaxPriority) return "priority " + std::to_string(data.priority);
    if (data.universe < 1 || data.universe > kSacnMaxUniverse) return "universe " + std::to_string(data.universe);
    if (data.source_name.size() > 64) return "a source name of " + std::to_string(data.source_name.size());
    const auto again = parse_sacn(sacn_packet(data));
    if (!again) return "rebuilt and refused: " + again.error().message;
    if (again->cid != data.cid || again->priority != data.priority || again->sequence != data.sequence ||
        again->preview != data.preview || again->terminated != data.terminated || again->universe != data.universe ||
        again->start_code != data.start_code || again->slots != data.slots ||
        again->source_name != data.source_name.substr(0, 63))
        return "rebuilt to other fields";
    return {};
}

TEST(NetworkFuzz, MutatedPacketsNeverCrashAndEveryRefusalIsOneLine) {
    const std::uint64_t seed = setting("PREVIS_FUZZ_SEED", 25);
    const std::uint64_t iterations = setting("PREVIS_FUZZ_ITERATIONS", 200000);
    const std::vector<FuzzSeed> corpus = fuzz_corpus();
    Mutator mutator(seed);
    // Every port-address and universe the corpus names, and a few more senders than a table holds.
    DmxReceiver receiver({.artnet = {{{0, 0, 0}, 1}, {{0, 0, 1}, 2}, {{1, 2, 1}, 3}, {{0, 1, 0}, 4}},
                          .sacn = {1, 7, 8}},
                         {127, 0, 0, 1});
    auto now = Clock::time_point{} + 100s;
    std::uint64_t accepted[2] = {}, refused[2] = {};
    std::set<std::string> shapes;
    const auto report = [&](std::uint64_t i, const Bytes& p, const std::string& what) {
        ADD_FAILURE() << what << "\n  seed " << seed << ", iteration " << i << ", packet " << hex(p);
    };
    for (std::uint64_t i = 0; i < iterations; ++i) {
        const FuzzSeed& origin = corpus[mutator.below(corpus.size())];
        const Bytes p = mutator.mutate(origin.bytes, origin.protocol, corpus);
        now += std::chrono::microseconds(100 + mutator.below(2000));

        const auto artnet = parse_artnet(p);
        std::string bad = artnet ? bad_artnet(*artnet, p) : bad_message(artnet.error().message);
        if (!bad.empty()) return report(i, p, "Art-Net: " + bad);
        const auto sacn = parse_sacn(p);
        bad = sacn ? bad_sacn(*sacn) : bad_message(sacn.error().message);
        if (!bad.empty()) return report(i, p, "sACN: " + bad);

        const bool is_artnet = origin.protocol == Protocol::artnet;
        const bool parsed_ok = is_artnet ? artnet.has_value() : sacn.has_value();
        ++(parsed_ok ? accepted : refused)[is_artnet];
        if (!parsed_ok) shapes.insert(shape(is_artnet ? artnet.error().message : sacn.error().message));

        const std::uint32_t from = 0xC0A80000u | static_cast<std::uint32_t>(mutator.below(24));
        const auto replies = receiver.receive(origin.protocol, p, from, 6454, now);
        for (const Bytes& reply : replies)
            if (reply.size() != kArtPollReplySize) return report(i, p, "a reply of " + std::to_string(reply.size()));
        if (i % 1000 == 999) receiver.expire(now);
        if (bad = bad_message(receiver.stats().last_refusal); !receiver.stats().last_refusal.empty() && !bad.empty())
            return report(i, p, "the receiver's last refusal: " + bad);
        if (receiver.sources().size() > kMaxSourcesPerUniverse * receiver.universes().size())
            return report(i, p, std::to_string(receiver.sources().size()) + " sources");
    }
    EXPECT_EQ(receiver.stats().datagrams, iterations);
    EXPECT_EQ(receiver.universes().size(), 8u);
    // The mutants reach past the first check, both ways, for both protocols: a fuzzer whose
    // every mutant is refused at the header tests nothing.
    for (const int artnet : {0, 1}) {
        EXPECT_GT(accepted[artnet], iterations / 20) << (artnet ? "Art-Net" : "sACN");
        EXPECT_GT(refused[artnet], iterations / 20) << (artnet ? "Art-Net" : "sACN");
    }
    EXPECT_GE(shapes.size(), 15u);
    EXPECT_GT(receiver.stats().applied, iterations / 20);
    std::printf(
        "%llu mutants (seed %llu): Art-Net %llu accepted, %llu refused; sACN %llu accepted, %llu refused; "
        "%zu kinds of refusal; %llu applied\n",
        static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(seed),
        static_cast<unsigned long long>(accepted[1]), static_cast<unsigned long long>(refused[1]),
        static_cast<unsigned long long>(accepted[0]), static_cast<unsigned long long>(refused[0]), shapes.size(),
        static_cast<unsigned long long>(receiver.stats().applied));
}

// The corpus itself: every seed is a valid packet of its protocol, so mutation starts from packets
// that reach every layer.
TEST(NetworkFuzz, TheCorpusIsValidPackets) {
    for (const FuzzSeed& seed : fuzz_corpus()) {
        if (seed.protocol == Protocol::artnet) {
            const auto parsed = parse_artnet(seed.bytes);
            EXPECT_TRUE(parsed) << seed.name << ": " << parsed.error().message;
        } else if (!is_sacn_extended(seed.bytes)) {
            const auto parsed = parse_sacn(seed.bytes);
            EXPECT_TRUE(parsed) << seed.name << ": " << parsed.error().message;
        }
    }
}

}  // namespace
}  // namespace previs::control
