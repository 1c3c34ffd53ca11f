// `previs console`: a Modbus TCP client of previs's register map. One-shot writes of
// universe.slot=value and presses of the GO / BACK / SNAPSHOT coils, or a built-in chase or a cue
// list over a show's patch at 44 Hz that counts refusals and rides out the server going away.
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <csignal>
#include <functional>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "stop_signal.hpp"
#include "previs/control/chase.hpp"
#include "previs/control/client.hpp"
#include "previs/control/server.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

namespace {

int failure(const std::string& message) {
    std::cerr << "previs: " << message << "\n";
    return EXIT_FAILURE;
}

struct SlotWrite {
    int universe = 0, slot = 0, value = 0;
};

bool parse_int(std::string_view text, int& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc{} && end == text.data() + text.size();
}

// "U.S=V[,U.S=V...]"; the range of each is checked here, the universe count by the server.
Result<std::vector<SlotWrite>> parse_writes(const std::string& text) {
    std::vector<SlotWrite> writes;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string item = text.substr(at, comma - at);
        const auto dot = item.find('.'), eq = item.find('=');
        SlotWrite w;
        if (dot == std::string::npos || eq == std::string::npos || eq < dot ||
            !parse_int(std::string_view(item).substr(0, dot), w.universe) ||
            !parse_int(std::string_view(item).substr(dot + 1, eq - dot - 1), w.slot) ||
            !parse_int(std::string_view(item).substr(eq + 1), w.value))
            return fail("--set: \"" + item + "\": expected UNIVERSE.SLOT=VALUE, e.g. 1.5=255");
        if (w.universe < 1 || w.universe > 128)
            return fail("--set: \"" + item + "\": universe " + std::to_string(w.universe) + " is not 1..128");
        if (w.slot < 1 || w.slot > 512)
            return fail("--set: \"" + item + "\": slot " + std::to_string(w.slot) + " is not 1..512");
        if (w.value < 0 || w.value > 255)
            return fail("--set: \"" + item + "\": value " + std::to_string(w.value) + " is not 0..255");
        writes.push_back(w);
        at = comma + 1;
    }
    return writes;
}

// Chases and cue lists at 44 Hz

// The refusals a chase counts, by the Modbus exception the server answered with.
struct RefusalKind {
    int code;
    const char* name;
};
constexpr std::array<RefusalKind, 4> kRefusals{{
    {EMBXILADD, "illegal data address"},
    {EMBXILVAL, "illegal data value"},
    {EMBXILFUN, "illegal function"},
    {0, "other exception"},
}};

// Which refusal a failed request's message reports, nullopt where it is no Modbus exception but
// the connection failing (reset, closed, timed out). Client messages end with modbus_strerror's
// text for the errno, which is all that is left of it.
std::optional<std::size_t> refusal_of(const std::string& message) {
    const auto ends_with = [&](int code) {
        const std::string text = std::string(": ") + modbus_strerror(code);
        return message.size() >= text.size() && message.compare(message.size() - text.size(), text.size(), text) == 0;
    };
    for (std::size_t i = 0; i + 1 < kRefusals.size(); ++i)
        if (ends_with(kRefusals[i].code)) return i;
    for (const int code : {EMBXSFAIL, EMBXACK, EMBXSBUSY, EMBXNACK, EMBXMEMPAR, EMBXGPATH, EMBXGTAR})
        if (ends_with(code)) return kRefusals.size() - 1;
    return std::nullopt;
}

// "101-107, 201-209": runs of consecutive numbers as ranges.
std::string number_ranges(std::vector<int> numbers) {
    std::sort(numbers.begin(), numbers.end());
    numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
    std::ostringstream out;
    for (std::size_t i = 0; i < numbers.size();) {
        std::size_t j = i;
        while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
        out << (i > 0 ? ", " : "") << numbers[i];
        if (j > i) out << "-" << numbers[j];
        i = j + 1;
    }
    return out.str();
}

// The rig fixtures --fixtures names (all of them when it is empty); a number the rig lacks is an
// error naming it and the show.
Result<std::vector<std::size_t>> chosen_fixtures(const Rig& rig, const std::string& text,
                                                 const std::filesystem::path& show) {
    std::vector<std::size_t> all(rig.fixtures.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    if (text.find_first_not_of(' ') == std::string::npos) return all;
    const auto numbers = parse_fixture_numbers(text);
    if (!numbers || numbers->empty())
        return fail("--fixtures: \"" + text + "\" is not a list of fixture numbers (e.g. \"101-104, 201\")");
    std::vector<int> missing;
    for (const int n : *numbers) {
        const bool known =
            std::any_of(rig.fixtures.begin(), rig.fixtures.end(), [&](const Fixture& f) { return f.number == n; });
        if (!known && std::find(missing.begin(), missing.end(), n) == missing.end()) missing.push_back(n);
    }
    if (!missing.empty()) {
        std::string list;
        for (const int n : missing) list += (list.empty() ? "" : ", ") + std::to_string(n);
        return fail("--fixtures: no fixture" + std::string(missing.size() > 1 ? "s " : " ") + list + " in " +
                    show.string());
    }
    return fixtures_numbered(rig, *numbers);
}

// What the console sends at 44 Hz: the looks of some fixtures as a function of time, for a
// built-in chase or a cue list played console-side.
struct Stream {
    std::string name;                   // "chase figure8", "play cues.json"
    std::vector<std::size_t> fixtures;  // indices into the rig
    std::function<std::vector<control::ChaseLook>(double t)> looks;  // one per `fixtures`
    double duration_s = 0.0;            // > 0: stop then
};

int send_stream(const Rig& rig, const Stream& stream, const std::string& host, int port) {
    const std::vector<std::size_t>& chosen = stream.fixtures;
    const std::string where = host + ":" + std::to_string(port);
    std::vector<int> numbers;
    std::set<int> universes;
    for (const std::size_t i : chosen) {
        numbers.push_back(rig.fixtures[i].number);
        universes.insert(rig.fixtures[i].universe);
    }
    std::string universe_list;
    for (const int u : universes) universe_list += (universe_list.empty() ? "" : ", ") + std::to_string(u);
    const std::string& name = stream.name;
    std::cout << name << ": " << chosen.size() << (chosen.size() == 1 ? " fixture (" : " fixtures (")
              << number_ranges(numbers) << ") in universe" << (universes.size() == 1 ? " " : "s ") << universe_list
              << " at 44 Hz to " << where << std::endl;

    const StopOnSignal stop;
    std::signal(SIGPIPE, SIG_IGN);  // a server gone away is a failed write, not the end of us

    using Clock = std::chrono::steady_clock;
    constexpr long kHz = 44;  // a full DMX universe's refresh rate
    const auto start = Clock::now();
    const auto end =
        stream.duration_s > 0
            ? start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stream.duration_s))
            : Clock::time_point::max();
    // Frame n goes out at start + n / 44 s, whatever the previous ones took: a steady schedule.
    const auto frame_time = [&](long n) { return start + std::chrono::nanoseconds(n * 1'000'000'000L / kHz); };
    const auto frames_by = [&](Clock::time_point t) {  // the first frame due at or after t
        const long ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t - start).count();
        return (ns * kHz + 999'999'999L) / 1'000'000'000L;
    };
    constexpr auto kRetry = std::chrono::milliseconds(500);

    std::optional<control::Client> client;
    bool answered = false;  // the server has answered a request
    bool waiting = false;   // "waiting for" said, nothing answered yet
    bool lost = false;      // "connection lost" said, nothing answered since
    long next = 0;          // the next frame's number
    auto next_attempt = start;
    std::uint64_t frames = 0, requests = 0, reconnects = 0;
    std::array<std::uint64_t, kRefusals.size()> refused{};
    // An answer, refusals included, is what shows the connection works: a peer that accepts and
    // then closes (one outside --allow) is not taken for a server that came back.
    const auto on_answer = [&] {
        ++requests;
        if (lost) {
            std::cout << "reconnected to " << where << std::endl;
            ++reconnects;
        } else if (waiting) {
            std::cout << "connected to " << where << std::endl;
        }
        answered = true;
        lost = waiting = false;
    };
    // Away from the server the frames stand still but the clock does not: both end the chase.
    while (!stop.requested() && frame_time(next) < end && Clock::now() < end) {
        if (!client) {
            // At most one attempt every kRetry, however fast connections fail or drop.
            if (Clock::now() < next_attempt) {
                std::this_thread::sleep_until(std::min(next_attempt, end));
                continue;
            }
            next_attempt = Clock::now() + kRetry;
            auto connected = control::Client::connect(host, port);
            if (!connected) {
                if (!answered && !waiting) std::cout << "waiting for " << where << std::endl;
                waiting = !answered;
                continue;
            }
            client = std::move(*connected);
            // The chase's time kept running while away: go on with the frame due now, not with a
            // burst of the ones missed.
            next = std::max(next, frames_by(Clock::now()));
            continue;
        }
        std::this_thread::sleep_until(frame_time(next));
        if (stop.requested()) break;
        const double t = std::chrono::duration<double>(frame_time(next) - start).count();
        const std::vector<control::ChaseLook> looks = stream.looks(t);
        bool sent_all = true;
        for (const control::FootprintWrite& w : control::chase_writes(rig, chosen, looks)) {
            const auto sent = client->write_registers(control::Client::register_of(w.universe, w.slot), w.values);
            if (sent) {
                on_answer();
                continue;
            }
            if (const auto kind = refusal_of(sent.error().message)) {
                on_answer();
                if (refused[*kind]++ == 0)
                    std::cerr << "previs: fixture " << rig.fixtures[w.fixture].number
                              << " refused: " << sent.error().message << std::endl;
                continue;
            }
            if (!lost && !waiting) std::cerr << "previs: " << where << ": connection lost; reconnecting" << std::endl;
            lost = !waiting;
            client.reset();
            sent_all = false;
            break;
        }
        if (sent_all) ++frames;
        ++next;
        // Fallen behind by more than a frame (a stalled server): skip, never burst.
        next = std::max(next, frames_by(Clock::now()) - 1);
    }

    std::uint64_t refusals = 0;
    for (const std::uint64_t n : refused) refusals += n;
    std::cout << name << " stopped: " << frames << " frames, " << requests << " requests, " << refusals
              << " refused (";
    for (std::size_t i = 0; i < kRefusals.size(); ++i) {
        if (i + 1 == kRefusals.size() && refused[i] == 0) break;  // other exceptions only where there were any
        std::cout << (i > 0 ? ", " : "") << refused[i] << " " << kRefusals[i].name;
    }
    std::cout << "), " << reconnects << (reconnects == 1 ? " reconnect" : " reconnects") << std::endl;
    if (!answered) return failure(where + ": no answer from the server");
    return refusals == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int run_chase(const ConsoleOptions& options, const std::string& host, int port) {
    const std::optional<control::Chase> chase = control::parse_chase(options.chase);
    if (!chase) return failure("--chase: \"" + options.chase + "\" is not figure8, gobo, color or wave");
    auto show = io::load_show(options.show);
    if (!show) return failure(show.error().message);
    if (show->rig.fixtures.empty()) return failure(options.show.string() + ": the show has no fixtures to chase");
    const auto chosen = chosen_fixtures(show->rig, options.fixtures, options.show);
    if (!chosen) return failure(chosen.error().message);
    Stream stream{"chase " + std::string(control::chase_name(*chase)), *chosen,
                  [&](double t) { return control::chase_looks(*chase, show->rig, show->fixture_states, *chosen, t); },
                  options.seconds};
    return send_stream(show->rig, stream, host, port);
}

// The cue list played console-side: its replay timeline (GO to the first cue, each next one
// once the last is complete and has held 2 s, follows by themselves), the fades computed here
// and every fixture's mode sent at 44 Hz.
int run_play(const ConsoleOptions& options, const std::string& host, int port) {
    auto show = io::load_show(options.show);
    if (!show) return failure(show.error().message);
    auto list = io::load_cues(options.play, show->rig);
    if (!list) return failure(list.error().message);
    if (list->cues.empty()) return failure(options.play.string() + ": the cue list is empty");
    const auto chosen = chosen_fixtures(show->rig, options.fixtures, options.show);
    if (!chosen) return failure(chosen.error().message);
    const Timeline timeline = replay_timeline(*list, 0, list->cues.size() - 1, 2.0);
    std::optional<std::size_t> shown;  // the cue last said
    const auto looks = [&](double t) {
        const PlaybackState state = evaluate_playback(*list, timeline.events, show->fixture_states, t);
        if (state.current && state.current != shown) {
            shown = state.current;
            const Cue& cue = list->cues[*shown];
            std::cout << "cue " << cue.number.text() << (cue.label.empty() ? "" : " " + cue.label) << std::endl;
        }
        const std::vector<FixtureState> states = apply_playback(state, show->fixture_states);
        std::vector<control::ChaseLook> out;
        for (const std::size_t f : *chosen) {
            control::ChaseLook look{states[f], {}};
            const Fixture& fixture = show->rig.fixtures[f];
            if (const DmxMode* mode = show->rig.types[fixture.type].find_mode(fixture.mode))
                look.params = mode_params(*mode);
            out.push_back(look);
        }
        return out;
    };
    const double duration = options.seconds > 0 ? options.seconds : timeline.end_s;
    return send_stream(show->rig, {"play " + options.play.filename().string(), *chosen, looks, duration},
                       host, port);
}


}  // namespace

int run_console(const ConsoleOptions& options) {
    const auto endpoint = control::parse_endpoint(options.connect);
    if (!endpoint) return failure("--connect: " + endpoint.error().message);
    if (!options.chase.empty() && !options.play.empty())
        return failure("console: --chase and --play cannot be combined");
    if (!options.chase.empty() || !options.play.empty()) {
        if (!options.set.empty() || options.go || options.back || options.snapshot)
            return failure(std::string("console: ") + (options.play.empty() ? "--chase" : "--play") +
                           " cannot be combined with --set, --go, --back or --snapshot");
        return options.play.empty() ? run_chase(options, endpoint->first, endpoint->second)
                                    : run_play(options, endpoint->first, endpoint->second);
    }
    if (!options.fixtures.empty() || options.seconds > 0)
        return failure("console: --fixtures and --seconds need --chase or --play");
    std::vector<SlotWrite> writes;
    if (!options.set.empty()) {
        auto parsed = parse_writes(options.set);
        if (!parsed) return failure(parsed.error().message);
        writes = std::move(*parsed);
    }
    if (writes.empty() && !options.go && !options.back && !options.snapshot)
        return failure("console: nothing to send (--set, --go, --back or --snapshot)");

    auto client = control::Client::connect(endpoint->first, endpoint->second);
    if (!client) return failure(client.error().message);
    int refused = 0;
    for (const SlotWrite& w : writes) {
        const auto sent = client->write_register(control::Client::register_of(w.universe, w.slot),
                                                 static_cast<std::uint16_t>(w.value));
        if (!sent) {
            std::cerr << "previs: " << w.universe << "." << w.slot << "=" << w.value
                      << " refused: " << sent.error().message << "\n";
            ++refused;
            continue;
        }
        std::cout << w.universe << "." << w.slot << "=" << w.value << "\n";
    }
    const std::pair<bool, control::Coil> presses[] = {{options.go, control::Coil::go},
                                                       {options.back, control::Coil::back},
                                                       {options.snapshot, control::Coil::snapshot}};
    for (const auto& [wanted, coil] : presses) {
        if (!wanted) continue;
        const std::string_view name = control::coil_name(coil);
        if (const auto sent = client->press(coil); !sent) {
            std::cerr << "previs: " << name << " refused: " << sent.error().message << "\n";
            ++refused;
            continue;
        }
        std::cout << name << "\n";
    }
    return refused == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

}  // namespace previs::app
