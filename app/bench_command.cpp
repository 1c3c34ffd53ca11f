// `previs bench`: the benchmarks are previs::bench's; here their failures end the command as every
// command's do.
#include <cstdlib>

#include "commands.hpp"
#include "failure.hpp"

namespace previs::app {

namespace {

int exit_code(const Result<void>& ran) { return ran ? EXIT_SUCCESS : failure(ran.error().message); }

}  // namespace

int run_bench(const BenchOptions& options) { return exit_code(bench::run_frames(options)); }
int run_bench_network(const BenchOptions& options) { return exit_code(bench::run_modbus(options)); }
int run_bench_dmx(const BenchOptions& options) { return exit_code(bench::run_dmx(options)); }
int run_bench_stills(const BenchOptions& options) { return exit_code(bench::run_stills(options)); }
int run_bench_startup(const BenchOptions& options) { return exit_code(bench::run_startup(options)); }

}  // namespace previs::app
