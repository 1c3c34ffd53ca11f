#include "previs/control/network.hpp"

#include <algorithm>

#include "previs/core/network_source.hpp"

namespace previs::control {

StageSettings stage_settings(const NetworkOptions& options) {
    return {.network_timeout = std::chrono::duration<double>(options.timeout_s),
            .on_silence = options.release_on_silence ? Silence::release : Silence::hold};
}

Result<std::optional<ServerOptions>> network_server_options(const NetworkOptions& options) {
    if (!options.enabled) return std::nullopt;
    auto server = server_options(options.listen, options.allow, options.universes, options.idle_timeout_s);
    if (!server) return std::unexpected(server.error());
    return std::optional{std::move(*server)};
}

Result<std::optional<NetInputOptions>> network_input_options(const NetworkOptions& options,
                                                             const DmxInput& show_input) {
    NetInputOptions input;
    input.interface = options.dmx_interface;
    const auto add_artnet = [&](const ArtNetPort& port) {
        if (std::ranges::find(input.map.artnet, port) == input.map.artnet.end()) input.map.artnet.push_back(port);
    };
    const auto add_sacn = [&](int u) {
        if (std::ranges::find(input.map.sacn, u) == input.map.sacn.end()) input.map.sacn.push_back(u);
    };
    for (const ArtNetRoute& r : show_input.artnet) add_artnet({{r.net, r.sub_net, r.universe}, r.previs_universe});
    for (const int u : show_input.sacn) add_sacn(u);
    for (const std::string& text : options.artnet) {
        auto port = parse_artnet_port(text);
        if (!port) return std::unexpected(port.error());
        add_artnet(*port);
    }
    for (const std::string& text : options.sacn) {
        auto universes = parse_sacn_universes(text);
        if (!universes) return std::unexpected(universes.error());
        for (const int u : *universes) add_sacn(u);
    }
    if (!options.enabled || (input.map.artnet.empty() && input.map.sacn.empty())) return std::nullopt;
    return std::optional{std::move(input)};
}

Result<Network> Network::start(const NetworkOptions& options, const DmxInput& show_input, Start mode) {
    const auto server_options = network_server_options(options);
    if (!server_options) return std::unexpected(server_options.error());
    const auto input_options = network_input_options(options, show_input);
    if (!input_options) return std::unexpected(input_options.error());
    Network network;
    if (*server_options) {
        if (auto started = Server::start(**server_options); started) {
            network.server_ = std::move(*started);
            network.started_.push_back("listening on " + network.server_->address());
        } else if (mode == Start::all_or_nothing) {
            return std::unexpected(started.error());
        } else {
            network.warnings_.push_back(started.error().message + " (the window runs without the network)");
        }
    } else {
        network.started_.push_back("network off");
    }
    if (*input_options) {
        if (auto started = NetInput::start(**input_options); started) {
            network.input_ = std::move(*started);
            network.started_.push_back("listening for " + network.input_->description());
        } else if (mode == Start::all_or_nothing) {
            return std::unexpected(started.error());
        } else {
            network.warnings_.push_back(started.error().message + " (the window runs without Art-Net and sACN)");
        }
    }
    return network;
}

NetworkFrame Network::poll() {
    NetworkFrame frame;
    if (server_) frame.coils = server_->take_presses();
    frame.presses = playback_presses(frame.coils);
    frame.universes = latest_universes(server_ ? server_->snapshot() : std::vector<Universe>{},
                                       input_ ? input_->snapshot() : std::vector<Universe>{});
    return frame;
}

void Network::report_frame(std::uint32_t frames, std::uint32_t frame_us) {
    if (server_) server_->report_frame(frames, frame_us);
}

}  // namespace previs::control
