// `previs console`: a Modbus TCP client of previs's register map. One-shot writes of
// universe.slot=value and presses of the GO / BACK / SNAPSHOT coils, or a built-in chase or a cue
// list over a show's patch at 44 Hz that counts refusals and rides out the server going away.
// With --protocol artnet or sacn the chase or cue list goes out as whole universes over UDP.
#include <algorithm>
#include <csignal>
#include <functional>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "stop_signal.hpp"
#include "previs/core/text.hpp"
#include "previs/control/chase.hpp"
#include "previs/control/dmx_sender.hpp"
#include "previs/control/modbus_client.hpp"
#include "previs/control/modbus_sender.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/control/slot_writes.hpp"
#include "previs/core/fixture_numbers.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

namespace {

// The rig fixtures --fixtures names (all of them when it is empty); a number the rig lacks is an
// error naming it.
Result<std::vector<std::size_t>> chosen_fixtures(const Rig& rig, const std::string& text) {
    std::vector<std::size_t> all(rig.fixtures.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    if (text.find_first_not_of(' ') == std::string::npos) return all;
    auto chosen = select_numbered(rig, text);
    if (!chosen) return fail("--fixtures: " + chosen.error().message);
    return chosen;
}

// The stream sent at 44 Hz (control::Sender), its lines on stdout and its problems on stderr.
int send_modbus(const Rig& rig, control::SenderStream stream, const std::string& host, int port) {
    const control::Sender sender(rig, std::move(stream), host, port);
    std::cout << sender.header() << std::endl;
    const StopOnSignal stop;
    std::signal(SIGPIPE, SIG_IGN);  // a server gone away is a failed write, not the end of us
    const control::SenderOutput out{[](const std::string& line) { std::cout << line << std::endl; },
                                    [](const std::string& line) { std::cerr << "previs: " << line << std::endl; }};
    const control::SenderStats stats =
        sender.run(control::SenderClock::steady(), out, [&] { return stop.requested(); });
    std::cout << sender.summary(stats) << std::endl;
    if (!stats.answered) return failure(sender.where() + ": no answer from the server");
    return stats.refusals() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// The stream sent at 44 Hz over Art-Net or sACN (control::DmxSender).
int send_dmx(const Rig& rig, std::span<const FixtureState> base, control::SenderStream stream,
             const control::DmxDestination& destination) {
    const control::DmxSender sender(rig, base, std::move(stream), destination);
    std::cout << sender.header() << std::endl;
    const StopOnSignal stop;
    const auto stats = sender.run(control::SenderClock::steady(), [&] { return stop.requested(); });
    if (!stats) return failure(stats.error().message);
    std::cout << sender.summary(*stats) << std::endl;
    return stats->failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

// How a stream goes out: over the protocol and to where the options say.
using StreamSink = std::function<int(const Show&, control::SenderStream)>;

int run_chase(const ConsoleOptions& options, const StreamSink& send_stream) {
    const std::optional<control::Chase> chase = control::parse_chase(options.chase);
    if (!chase) return failure("--chase: " + in_quotes(options.chase) + " is not figure8, gobo, color or wave");
    auto show = io::load_show(options.show);
    if (!show) return failure(show.error().message);
    if (show->rig.fixtures.empty()) return failure(options.show.string() + ": the show has no fixtures to chase");
    const auto chosen = chosen_fixtures(show->rig, options.fixtures);
    if (!chosen) return failure(chosen.error().message);
    control::SenderStream stream{"chase " + std::string(control::chase_name(*chase)), *chosen,
                                 [&](double t) {
                                     return control::chase_looks(*chase, show->rig, show->fixture_states, *chosen, t);
                                 },
                                 options.seconds};
    return send_stream(*show, std::move(stream));
}

// The cue list played console-side: its replay timeline (GO to the first cue, each next one
// once the last is complete and has held 2 s, follows by themselves), the fades computed here
// and every fixture's mode sent at 44 Hz.
int run_play(const ConsoleOptions& options, const StreamSink& send_stream) {
    auto show = io::load_show(options.show);
    if (!show) return failure(show.error().message);
    auto list = io::load_cues(options.play, show->rig, show->presets);
    if (!list) return failure(list.error().message);
    if (list->cues.empty()) return failure(options.play.string() + ": the cue list is empty");
    const auto chosen = chosen_fixtures(show->rig, options.fixtures);
    if (!chosen) return failure(chosen.error().message);
    const Timeline timeline = replay_timeline(*list, 0, list->cues.size() - 1, 2.0);
    std::optional<std::size_t> shown;  // the cue last said
    const auto looks = [&](double t) {
        PlaybackState state;
        auto looks =
            control::playback_looks(show->rig, *list, timeline.events, show->fixture_states, *chosen, t, state);
        if (state.current && state.current != shown) {
            shown = state.current;
            const Cue& cue = list->cues[*shown];
            std::cout << "cue " << cue.number.text() << (cue.label.empty() ? "" : " " + cue.label) << std::endl;
        }
        return looks;
    };
    const double duration = options.seconds > 0 ? options.seconds : timeline.end_s;
    return send_stream(*show, {"play " + options.play.filename().string(), *chosen, looks, duration});
}

// Art-Net and sACN: the chase or the cue list as whole universes.
int run_dmx_console(const ConsoleOptions& options) {
    control::DmxDestination destination;
    destination.protocol = options.protocol == "artnet" ? control::Protocol::artnet : control::Protocol::sacn;
    destination.priority = options.priority;
    destination.source_name = options.source_name;
    if (!options.connect.empty()) {
        const auto endpoint = control::parse_endpoint(options.connect);
        if (!endpoint) return failure("--connect: " + endpoint.error().message);
        destination.host = endpoint->first;
        destination.port = endpoint->second;
    }
    if (options.chase.empty() == options.play.empty())
        return failure("console --protocol " + options.protocol +
                       ": give --chase or --play (--set, --go, --back and "
                       "--snapshot are Modbus's)");
    if (!options.set.empty() || options.go || options.back || options.snapshot)
        return failure("console --protocol " + options.protocol + ": --set, --go, --back and --snapshot are Modbus's");
    const StreamSink sink = [&](const Show& show, control::SenderStream stream) {
        return send_dmx(show.rig, show.fixture_states, std::move(stream), destination);
    };
    return options.play.empty() ? run_chase(options, sink) : run_play(options, sink);
}

}  // namespace

int run_console(const ConsoleOptions& options) {
    if (options.protocol != "modbus") return run_dmx_console(options);
    const auto endpoint = control::parse_endpoint(options.connect.empty() ? "127.0.0.1:1502" : options.connect);
    if (!endpoint) return failure("--connect: " + endpoint.error().message);
    if (!options.chase.empty() && !options.play.empty())
        return failure("console: --chase and --play cannot be combined");
    if (!options.chase.empty() || !options.play.empty()) {
        if (!options.set.empty() || options.go || options.back || options.snapshot)
            return failure(std::string("console: ") + (options.play.empty() ? "--chase" : "--play") +
                           " cannot be combined with --set, --go, --back or --snapshot");
        const StreamSink sink = [&](const Show& show, control::SenderStream stream) {
            return send_modbus(show.rig, std::move(stream), endpoint->first, endpoint->second);
        };
        return options.play.empty() ? run_chase(options, sink) : run_play(options, sink);
    }
    if (!options.fixtures.empty() || options.seconds > 0)
        return failure("console: --fixtures and --seconds need --chase or --play");
    std::vector<control::SlotWrite> writes;
    if (!options.set.empty()) {
        auto parsed = control::parse_slot_writes(options.set);
        if (!parsed) return failure(parsed.error().message);
        writes = std::move(*parsed);
    }
    if (writes.empty() && !options.go && !options.back && !options.snapshot)
        return failure("console: nothing to send (--set, --go, --back or --snapshot)");

    auto client = control::Client::connect(endpoint->first, endpoint->second);
    if (!client) return failure(client.error().message);
    int refused = 0;
    for (const control::SlotWrite& w : writes) {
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
