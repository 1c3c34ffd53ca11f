// What opening an MVR costs as its fixture count grows (docs/exchange-formats.md, "MVR"): N
// pendants of the shared Vectorworks export's GDTF in one layer, unpatched (Address 0: previs
// patches them at the first free addresses), patched (each its own address), and unnamed (their
// messages' element paths counted by position). Past kMaxLights the open is refused, and the
// refusal should cost no more than reading the scene description.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "previs/io/mvr_file.hpp"
#include "zip_archive.hpp"

namespace previs {
namespace {

namespace fs = std::filesystem;

const fs::path source_dir = PREVIS_SOURCE_DIR;
const fs::path shared_mvr = source_dir / "tests/data/exchange/python-mvr-scene_objects.mvr";
const std::string pendant = "Custom@Light Instr Light Source Pendant 44deg";

enum class Kind { unpatched, patched, unnamed };

std::string fixture_xml(int i, Kind kind) {
    // The pendant's mode takes 1 slot: fixture i at slot i + 1 (absolute addresses run on across universes).
    const std::string address = kind == Kind::patched ? std::to_string(i + 1) : "0";
    const std::string name = kind == Kind::unnamed ? "" : " name=\"P\"";
    return "<Fixture" + name + " uuid=\"" + std::to_string(i) + "\"><Matrix>{1,0,0}{0,1,0}{0,0,1}{" +
           std::to_string(100 * (i % 200)) + "," + std::to_string(100 * (i / 200)) + ",5000}</Matrix><GDTFSpec>" +
           pendant + "</GDTFSpec><GDTFMode>DMX Mode</GDTFMode><Addresses><Address break=\"0\">" + address +
           "</Address></Addresses></Fixture>";
}

// The MVR of n fixtures, written once per (n, kind) into the temporary folder.
fs::path scene_file(int n, Kind kind) {
    const fs::path file = fs::temp_directory_path() /
                          ("previs-mvr-bench-" + std::to_string(n) + "-" + std::to_string(int(kind)) + ".mvr");
    if (fs::exists(file)) return file;
    std::string xml =
        "<?xml version=\"1.0\"?>\n<GeneralSceneDescription verMajor=\"1\" verMinor=\"6\"><Scene><Layers>"
        "<Layer name=\"L\" uuid=\"L\"><ChildList>";
    for (int i = 0; i < n; ++i) xml += fixture_xml(i, kind);
    xml += "</ChildList></Layer></Layers></Scene></GeneralSceneDescription>";
    const auto gdtf = io::ZipArchive::open(shared_mvr, "MVR file")->read(pendant + ".gdtf", 1 << 20);
    const auto bytes = io::zip_bytes({{"GeneralSceneDescription.xml", xml}, {pendant + ".gdtf", *gdtf}}, "bench");
    std::ofstream(file, std::ios::binary) << *bytes;
    return file;
}

void open(benchmark::State& state, Kind kind) {
    const int n = int(state.range(0));
    const fs::path file = scene_file(n, kind);
    bool opened = false;
    for (auto _ : state) {
        const auto show = io::load_mvr_show(file, source_dir / "gobos");
        opened = show.has_value();
        benchmark::DoNotOptimize(show);
    }
    state.SetLabel(opened ? "opened" : "refused");
}

void Unpatched(benchmark::State& state) { open(state, Kind::unpatched); }
void Patched(benchmark::State& state) { open(state, Kind::patched); }
void Unnamed(benchmark::State& state) { open(state, Kind::unnamed); }

BENCHMARK(Unpatched)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(16384)->Arg(40000)->Unit(benchmark::kMillisecond);
BENCHMARK(Patched)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(16384)->Arg(40000)->Unit(benchmark::kMillisecond);
BENCHMARK(Unnamed)->Arg(1000)->Arg(4000)->Arg(10000)->Arg(16384)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace previs
