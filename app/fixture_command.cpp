// `previs fixture`: what previs makes of a fixture type file (.gdtf, .qxf or previs's own JSON),
// printed as core's describe_type words it.
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "failure.hpp"
#include "previs/core/text.hpp"
#include "previs/core/type_report.hpp"
#include "previs/io/fixture_type_file.hpp"

namespace previs::app {

int run_fixture(const FixtureOptions& options) {
    auto type = io::load_fixture_type(options.file);
    if (!type) return failure(type.error().message);
    const DmxMode* mode = nullptr;
    if (options.mode) {
        mode = type->find_mode(*options.mode);
        if (!mode) {
            std::string modes;
            for (const DmxMode& m : type->modes) modes += (modes.empty() ? "" : ", ") + in_quotes(m.name);
            return failure("--mode: " + options.file.string() + " has no mode " + in_quotes(*options.mode) +
                           " (its modes: " + modes + ")");
        }
    }
    for (const std::string& line : describe_type(*type, mode)) std::cout << line << "\n";
    return EXIT_SUCCESS;
}

void print_import_losses(const Show& show, bool verbose) {
    // A type's line is previs's; the losses --verbose lists under it are indented, without the prefix.
    for (const std::string& line : import_loss_report(show, verbose))
        std::cerr << (line.starts_with("  ") ? "" : "previs: ") << line << "\n";
}

}  // namespace previs::app
