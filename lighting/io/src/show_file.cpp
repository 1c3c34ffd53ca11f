#include "previs/io/show_file.hpp"

#include <algorithm>
#include <cstdlib>

#include "json_reader.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/venue_file.hpp"

namespace previs::io {

std::filesystem::path default_gobo_dir() {
    if (const char* dir = std::getenv("PREVIS_DATA_DIR")) return std::filesystem::path(dir) / "gobos";
    return std::filesystem::path(PREVIS_DATA_DIR) / "gobos";
}

namespace {

Result<Spot> read_spot(const JsonNode& node) {
    PREVIS_CHECK(node.expect_object({"name", "position", "mounting", "pan", "tilt", "beam_angle",
                                       "gobo", "color", "intensity", "candela", "edge_softness"}));
    Spot s;
    PREVIS_TRY(name, node.string("name"));
    PREVIS_TRY(position, node.vec3("position", s.position));
    PREVIS_TRY(mounting, node.vec3("mounting", s.mounting_deg));
    PREVIS_TRY(pan, node.number("pan", s.pan_deg));
    PREVIS_TRY(tilt, node.number("tilt", s.tilt_deg));
    PREVIS_TRY(beam, node.number_in("beam_angle", s.beam_angle_deg, 0.0f, 180.0f, true));
    PREVIS_TRY(color, node.unit_vec3("color", s.color));
    PREVIS_TRY(intensity, node.number_in("intensity", s.intensity, 0.0f, 1.0f, false));
    PREVIS_TRY(candela, node.number_in("candela", s.candela, 0.0f, 1e7f, true));
    PREVIS_TRY(softness, node.number_in("edge_softness", s.edge_softness, 0.0f, 1.0f, false));
    s.name = name;
    s.position = position;
    s.mounting_deg = mounting;
    s.pan_deg = pan;
    s.tilt_deg = tilt;
    s.beam_angle_deg = beam;
    s.color = color;
    s.intensity = intensity;
    s.candela = candela;
    s.edge_softness = softness;
    if (node.has("gobo")) {
        PREVIS_TRY(gobo, node.string("gobo"));
        s.gobo = gobo;
    }
    return s;
}

// A bare name is one of ours (gobo_dir/NAME.png); anything with a slash or dot is a path.
std::filesystem::path gobo_path(const std::string& gobo, const std::filesystem::path& show_dir,
                                const std::filesystem::path& gobo_dir) {
    if (gobo.find_first_of("/.") != std::string::npos) return show_dir / gobo;
    return gobo_dir / (gobo + ".png");
}

}  // namespace

Result<Show> load_show(const std::filesystem::path& file, const std::filesystem::path& gobo_dir) {
    PREVIS_TRY(json, parse_json_file(file));
    const JsonNode root(json, file.string(), "");
    PREVIS_CHECK(root.expect_object({"venue", "exposure_ev100", "house_lux", "spots"}));
    Show show;
    PREVIS_TRY(venue_name, root.string("venue"));
    PREVIS_TRY(venue, load_venue(file.parent_path() / venue_name));
    show.venue = std::move(venue);
    PREVIS_TRY(ev, root.number_in("exposure_ev100", show.exposure_ev100, -10.0f, 30.0f, false));
    PREVIS_TRY(house, root.number_in("house_lux", show.house_lux, 0.0f, 1e5f, false));
    show.exposure_ev100 = ev;
    show.house_lux = house;

    if (!root.has("spots")) return std::unexpected(root.error("missing field \"spots\""));
    const JsonNode spots = root.child("spots");
    PREVIS_CHECK(spots.expect_array());
    for (std::size_t i = 0; i < spots.value().size(); ++i) {
        const JsonNode node = spots.element(i);
        PREVIS_TRY(spot, read_spot(node));
        for (const Spot& other : show.spots)
            if (other.name == spot.name)
                return std::unexpected(node.child("name").error("duplicate spot name \"" + spot.name + "\""));
        // Load each gobo image once, however many spots use it.
        std::size_t gobo = 0;
        while (gobo < show.gobos.size() && show.gobos[gobo].name != spot.gobo) ++gobo;
        if (gobo == show.gobos.size()) {
            const auto path = gobo_path(spot.gobo, file.parent_path(), gobo_dir);
            if (!std::filesystem::is_regular_file(path))
                return std::unexpected((node.has("gobo") ? node.child("gobo") : node).error(
                    "unknown gobo \"" + spot.gobo + "\" (no file " + path.string() + ")"));
            PREVIS_TRY(image, load_gobo_image(path));
            show.gobos.push_back({spot.gobo, std::move(image)});
        }
        spot.gobo_index = gobo;
        show.spots.push_back(std::move(spot));
    }
    return show;
}

}  // namespace previs::io

namespace previs::io {

Result<void> add_gobo_library(Show& show, const std::filesystem::path& gobo_dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(gobo_dir, ec))
        if (entry.path().extension() == ".png") files.push_back(entry.path());
    if (ec) return fail(gobo_dir.string() + ": cannot list gobos: " + ec.message());
    std::sort(files.begin(), files.end());
    std::vector<Gobo> added;
    for (const auto& file : files) {
        const std::string name = file.stem().string();
        if (std::any_of(show.gobos.begin(), show.gobos.end(), [&](const Gobo& g) { return g.name == name; }))
            continue;
        PREVIS_TRY(image, load_gobo_image(file));
        added.push_back({name, std::move(image)});
    }
    for (Gobo& g : added) show.gobos.push_back(std::move(g));
    return {};
}

}  // namespace previs::io
