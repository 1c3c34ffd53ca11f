// The control network as `serve` and the window run it: the Modbus TCP server and, when asked for,
// Art-Net and sACN input (each on its own I/O thread), started from one set of options and read
// once a frame as one snapshot: the coils pressed, then the universes, the later write of either
// protocol per universe.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "previs/control/net_input.hpp"
#include "previs/control/modbus_protocol.hpp"
#include "previs/control/modbus_server.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/core/stage.hpp"

namespace previs::control {

struct NetworkOptions {
    bool enabled = true;                    // --no-network: all of it off
    std::string listen = "127.0.0.1:1502";  // beyond loopback only when given explicitly
    int universes = 8;
    std::vector<std::string> allow;           // CIDR networks; empty: any peer
    double timeout_s = 3.0;                   // a universe silent this long is silent
    double idle_timeout_s = 30.0;             // a peer sending no request this long is closed
    bool release_on_silence = false;          // silent: give way to the sources underneath (else hold)
    std::vector<std::string> artnet;          // --artnet NET:SUB:UNI=U, repeatable
    std::vector<std::string> sacn;            // --sacn U or U-V, repeatable
    std::string dmx_interface = "127.0.0.1";  // Art-Net and sACN: the interface's IPv4 address
};

// The stage's silence setting those options describe.
StageSettings stage_settings(const NetworkOptions& options);

// The server those options describe, nullopt when --no-network; a bad option is one line naming it.
Result<std::optional<ServerOptions>> network_server_options(const NetworkOptions& options);

// Art-Net and sACN input as the show's dmx_input and those options describe it (the options add
// to the show's), nullopt when neither asks for either protocol (or --no-network); a bad option
// is one line naming it.
Result<std::optional<NetInputOptions>> network_input_options(const NetworkOptions& options, const DmxInput& show_input);

// One frame's worth of the network.
struct NetworkFrame {
    std::vector<Coil> coils;             // pressed since the last poll, in order (SNAPSHOT among them)
    std::vector<PlaybackPress> presses;  // the coils that are playback's
    std::vector<Universe> universes;     // latest_universes of both inputs
};

class Network {
public:
    // What a protocol that cannot start means: `serve` refuses to run; the window runs without it
    // and says so (warnings()).
    enum class Start { all_or_nothing, best_effort };

    // Options checked first: a bad one is refused in both modes.
    static Result<Network> start(const NetworkOptions& options, const DmxInput& show_input, Start mode);

    // Presses first, then the universes: a snapshot shows every write sent before its press.
    NetworkFrame poll();
    // The frame just drawn, for the Modbus status registers.
    void report_frame(std::uint32_t frames, std::uint32_t frame_us);

    Server* server() const { return server_.get(); }
    NetInput* input() const { return input_.get(); }
    // "listening on 127.0.0.1:1502", "listening for sACN on ...", "network off"
    const std::vector<std::string>& started() const { return started_; }
    // What could not start (best effort): "... (the window runs without the network)"
    const std::vector<std::string>& warnings() const { return warnings_; }

private:
    std::unique_ptr<Server> server_;
    std::unique_ptr<NetInput> input_;
    std::vector<std::string> started_, warnings_;
};

}  // namespace previs::control
