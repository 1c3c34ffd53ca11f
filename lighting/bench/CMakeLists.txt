# previs::bench - the benchmarks of `previs bench`: headless frame times, and the control network's
# latency and cost to frames, its consoles previs::control's own senders, cue stills per second, and start-up.
add_library(previs_bench
  src/bench_rig.cpp
  src/bench_show.cpp
  src/dmx_bench.cpp
  src/frame_bench.cpp
  src/load_blocks.cpp
  src/modbus_bench.cpp
  src/render_process.cpp
  src/startup_bench.cpp
  src/startup_trace.cpp
  src/stills_bench.cpp
  src/window_bench.cpp
)
add_library(previs::bench ALIAS previs_bench)
target_include_directories(previs_bench PUBLIC include)
target_link_libraries(previs_bench PUBLIC previs::core PRIVATE previs::io previs::render previs::control)
