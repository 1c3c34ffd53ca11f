// `previs console`: a Modbus TCP client of previs's register map. One-shot writes of
// universe.slot=value and presses of the GO / BACK / SNAPSHOT coils; refusals are reported.
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "previs/control/client.hpp"
#include "previs/control/server.hpp"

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

}  // namespace

int run_console(const ConsoleOptions& options) {
    const auto endpoint = control::parse_endpoint(options.connect);
    if (!endpoint) return failure("--connect: " + endpoint.error().message);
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
    static const char* const names[] = {"go", "back", "release", "snapshot"};
    for (const auto& [wanted, coil] : presses) {
        if (!wanted) continue;
        const char* name = names[static_cast<int>(coil)];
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
