// previs::io's fixture library: the built-in types for the window's search box, the search, and
// a type (with its gobo images) loaded into a show once, all or nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "previs/io/fixture_library.hpp"
#include "previs/io/fixture_type_file.hpp"

namespace fs = std::filesystem;
using namespace previs;

namespace {

const fs::path source_dir = PREVIS_SOURCE_DIR;

std::vector<std::string> gobo_names(const Show& show) {
    std::vector<std::string> names;
    for (const Gobo& g : show.gobos) names.push_back(g.name);
    return names;
}

TEST(FixtureLibrary, ListsEveryBuiltInTypeSorted) {
    const auto types = io::builtin_fixture_types();
    ASSERT_TRUE(types) << types.error().message;
    std::set<std::string> files;
    for (const auto& entry : fs::directory_iterator(source_dir / "lighting/profiles"))
        if (entry.path().extension() == ".json") files.insert(entry.path().stem().string());
    ASSERT_EQ(types->size(), files.size());
    for (const io::KnownType& t : *types) EXPECT_TRUE(files.count(t.file)) << t.file;
    EXPECT_TRUE(std::is_sorted(types->begin(), types->end(), [](const io::KnownType& a, const io::KnownType& b) {
        return std::tie(a.manufacturer, a.name) < std::tie(b.manufacturer, b.name);
    }));
    const auto profile =
        std::find_if(types->begin(), types->end(), [](const io::KnownType& t) { return t.file == "profile_1200"; });
    ASSERT_NE(profile, types->end());
    EXPECT_EQ(profile->manufacturer, "previs");
    EXPECT_EQ(profile->name, "Profile 1200 (modelled on a Robe BMFL Spot class profile)");
}

// The Patch tab's search finds the built-in hazer like any light.
TEST(FixtureLibrary, HasTheHazer) {
    const auto types = io::builtin_fixture_types();
    ASSERT_TRUE(types) << types.error().message;
    std::vector<std::string> found;
    for (const io::KnownType& t : *types)
        if (io::matches(t, "hazer")) found.push_back(t.file);
    EXPECT_EQ(found, std::vector<std::string>{"hazer"});
    Show show;
    const auto hazer = io::add_fixture_type(show, "hazer", source_dir);
    ASSERT_TRUE(hazer) << hazer.error().message;
    EXPECT_EQ(show.rig.types[*hazer].haze_percent, 40.0f);
    EXPECT_EQ(gobo_names(show), std::vector<std::string>{"open"}) << "no wheel, no image of its own";
}

TEST(FixtureLibrary, SearchFindsEveryWordIgnoringCase) {
    const io::KnownType profile{"profile_1200", "previs", "Profile 1200 (modelled on a Robe BMFL Spot class profile)"};
    EXPECT_TRUE(io::matches(profile, ""));
    EXPECT_TRUE(io::matches(profile, "robe bmfl"));
    EXPECT_TRUE(io::matches(profile, "  PREVIS   profile "));
    EXPECT_FALSE(io::matches(profile, "robe sharpy"));
    EXPECT_FALSE(io::matches(profile, "wash"));
}

TEST(FixtureLibrary, AddsATypeWithItsGobosOnce) {
    Show show;
    const auto beam = io::add_fixture_type(show, "beam_190", source_dir);
    ASSERT_TRUE(beam) << beam.error().message;
    EXPECT_EQ(*beam, 0u);
    ASSERT_EQ(show.rig.types.size(), 1u);
    EXPECT_EQ(show.rig.types[0].name, "Beam 190 (modelled on a Clay Paky Sharpy class beam)");
    ASSERT_EQ(show.type_refs.size(), 1u);
    EXPECT_EQ(show.type_refs[0].name, "beam_190");
    EXPECT_EQ(show.type_refs[0].file, "beam_190");
    // "open" and every image of its wheel, each once.
    const std::vector<std::string> names = gobo_names(show);
    EXPECT_EQ(names.front(), "open");
    for (const Wheel& w : show.rig.types[0].gobo_wheels)
        for (const WheelSlot& s : w.slots)
            if (!s.gobo.empty()) {
                EXPECT_EQ(std::count(names.begin(), names.end(), s.gobo), 1) << s.gobo;
            }
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());

    // The same file again is the show's own type; another type adds only the images it lacks.
    const auto again = io::add_fixture_type(show, "beam_190", source_dir);
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, 0u);
    EXPECT_EQ(show.rig.types.size(), 1u);
    const std::size_t images = show.gobos.size();
    const auto spot = io::add_fixture_type(show, "spot_60", source_dir);
    ASSERT_TRUE(spot) << spot.error().message;
    EXPECT_EQ(*spot, 1u);
    EXPECT_EQ(show.gobos.size(), images);  // spot_60's images are all beam_190's too
    const auto loaded = io::load_fixture_type(source_dir / "lighting/profiles/spot_60.json");
    ASSERT_TRUE(loaded);
    EXPECT_EQ(show.rig.types[1], *loaded);
}

TEST(FixtureLibrary, ARefNameInUseGetsANumber) {
    Show show;
    show.type_refs.push_back({"beam_190", "types/my_beam.json"});
    show.rig.types.push_back(FixtureType{});
    const auto beam = io::add_fixture_type(show, "beam_190", source_dir);
    ASSERT_TRUE(beam) << beam.error().message;
    EXPECT_EQ(show.type_refs[1].name, "beam_190 2");
}

TEST(FixtureLibrary, AnUnknownTypeAddsNothing) {
    Show show;
    const auto r = io::add_fixture_type(show, "nope", source_dir);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message,
              "unknown fixture type \"nope\" (no file " + (io::builtin_profile_dir() / "nope.json").string() + ")");
    const auto relative = io::add_fixture_type(show, "types/none.json", source_dir / "venues");
    ASSERT_FALSE(relative);
    EXPECT_EQ(relative.error().message, "unknown fixture type \"types/none.json\" (no file " +
                                            (source_dir / "venues/types/none.json").string() + ")");
    EXPECT_TRUE(show.rig.types.empty());
    EXPECT_TRUE(show.type_refs.empty());
    EXPECT_TRUE(show.gobos.empty());
}

}  // namespace
