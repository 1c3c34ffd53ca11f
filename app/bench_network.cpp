// `previs bench --network`: to be written.
#include <cstdlib>
#include <iostream>

#include "commands.hpp"

namespace previs::app {

int run_bench_network(const BenchOptions&) {
    std::cerr << "previs: bench --network is not built yet\n";
    return EXIT_FAILURE;
}

}  // namespace previs::app
