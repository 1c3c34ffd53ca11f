// `previs export-mvr`: a show's rig and venue as an MVR for the designer's other tools.
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::app {

int run_export_mvr(const ExportMvrOptions& options) {
    const auto failure = [](const std::string& message) {
        std::cerr << "previs: " << message << "\n";
        return EXIT_FAILURE;
    };
    if (!io::is_mvr_file(options.out)) return failure("--out: " + options.out.string() + " is not named .mvr");
    auto show = io::load_show(options.show);
    if (!show) return failure(show.error().message);
    if (auto saved = io::save_mvr(options.out, *show, options.show.parent_path()); !saved)
        return failure(saved.error().message);
    std::cout << options.out.string() << ": " << show->rig.fixtures.size() << " fixtures of " << show->rig.types.size()
              << " types, " << show->venue.objects.size() << " venue objects\n";
    return EXIT_SUCCESS;
}

}  // namespace previs::app
