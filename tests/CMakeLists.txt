find_package(GTest REQUIRED)
include(GoogleTest)

# FooTest: needs nothing. FooGLTest: needs a GL context (EGL; llvmpipe without a GPU).
add_executable(core_tests ProjectorTest.cpp MeshTest.cpp DmxDecodeTest.cpp PatchTest.cpp AimTest.cpp
                          FixtureSpotTest.cpp RaycastTest.cpp StageTest.cpp CueEditTest.cpp CueSessionTest.cpp CommandLineTest.cpp CommandRunTest.cpp SpreadTest.cpp
                          PlaybackTest.cpp ImageTest.cpp RigEditTest.cpp HistoryTest.cpp ExposureTest.cpp
                          AutosaveClockTest.cpp AtmosphereTest.cpp BodyDetailTest.cpp ParamTest.cpp ShowSessionTest.cpp
                          FreeSlotsTest.cpp LightCountTest.cpp TypeReportTest.cpp
                          PhotometryTest.cpp CellsTest.cpp LensGlowTest.cpp GroupTest.cpp PresetTest.cpp
                          ManualFocusTest.cpp SavedCameraTest.cpp)
target_link_libraries(core_tests PRIVATE previs::core GTest::gtest_main)
gtest_discover_tests(core_tests)

# The window's policy (previs::core, no window needed): the input queue, what to redraw, the
# render scale, the still picture's samples, how often the panels are painted.
add_executable(window_tests InputQueueTest.cpp ViewRedrawTest.cpp RenderScaleTest.cpp StillSamplesTest.cpp
                            PanelRefreshTest.cpp
                            CommandVerbsTest.cpp
                            SelectNewFixturesTest.cpp WindowPhasesTest.cpp)
target_link_libraries(window_tests PRIVATE previs::core GTest::gtest_main)
# The window benchmark's report lines (window_phases.hpp) are a header of previs::bench: its
# include folder alone, so these tests need no GL, no files and no network.
target_include_directories(window_tests PRIVATE ${PROJECT_SOURCE_DIR}/lighting/bench/include)
gtest_discover_tests(window_tests TEST_PREFIX "window.")

# Sanitizer builds: in a process that opened a GL context, LeakSanitizer reports blocks that it can
# no longer name the frames of by exit, so no suppression matches them: GStreamer's (loaded with
# OpenCV by OpenImageIO), and Mesa's, kept in its driver's globals until eglTerminate unloads it.
# The processes with a context (the GL suites and the `previs` the command-line suites run) are
# checked for addresses and undefined behaviour, not for leaks; the suites without GL check leaks too.
set(no_leak_check "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
if(PREVIS_SANITIZE)
  set(gl_suite_properties PROPERTIES ENVIRONMENT "${no_leak_check}")
endif()

add_executable(render_gl_tests RendererGLTest.cpp BeamPhotometryGLTest.cpp GlareGLTest.cpp)
target_link_libraries(render_gl_tests PRIVATE previs::render previs::io GTest::gtest_main)
target_compile_definitions(render_gl_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_TEST_IMAGES_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-images")
gtest_discover_tests(render_gl_tests ${gl_suite_properties})

# previs::io: show, venue, gobo, image and cue files read and written, atomic saves and autosave, the
# path rule and archives' members (no GL).
add_executable(io_tests ShowFileTest.cpp ShowWriteTest.cpp CueFileTest.cpp PresetFileTest.cpp ImageWriteTest.cpp FixtureLibraryTest.cpp
                        MvrFileTest.cpp PathRuleTest.cpp ShowSaveAsTest.cpp CommandFileTest.cpp PngWriteTest.cpp)
target_link_libraries(io_tests PRIVATE previs::io OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The MVR tests build archives with io's own zip_bytes.
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/lighting/io/src)
gtest_discover_tests(io_tests TEST_PREFIX "io.")

# The threaded parts' binaries list their tests at build time under ThreadSanitizer too, whose
# start on a loaded machine can pass gtest_discover_tests' default 5 s.
set(threaded_discovery DISCOVERY_TIMEOUT 60)

# previs::io's ImageSaver (a worker thread saving stills while the next renders).
add_executable(image_saver_tests ImageSaverTest.cpp)
target_link_libraries(image_saver_tests PRIVATE previs::io GTest::gtest_main)
gtest_discover_tests(image_saver_tests TEST_PREFIX "io." ${threaded_discovery} PROPERTIES LABELS threaded)

# The `previs` command line, run as a program. The window test needs an X server: it runs
# under xvfb-run and is skipped elsewhere.
add_executable(cli_tests CliTest.cpp StartupCliTest.cpp)
target_link_libraries(cli_tests PRIVATE previs::bench OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(cli_tests previs)
add_test(NAME cli COMMAND cli_tests --gtest_filter=-*Window*:*BenchNetwork*:StartupCliTest.*)
# The network benchmark's client threads against the Modbus server, and a render's start-up (the
# show read on another thread while the GL context starts): tests of their own, so that the
# ThreadSanitizer build runs them (label "threaded", below) without the rest of the command line.
add_test(NAME cli_bench_network COMMAND cli_tests --gtest_filter=*BenchNetwork*)
add_test(NAME cli_startup COMMAND cli_tests --gtest_filter=StartupCliTest.*)
add_test(NAME cli_window
         COMMAND xvfb-run -a -s "-screen 0 1280x720x24" $<TARGET_FILE:cli_tests> --gtest_filter=*Window*)
# The window's layout persists in a folder of the build, not the user's ~/.config.
set_tests_properties(cli_window PROPERTIES ENVIRONMENT "PREVIS_XVFB=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config")

# Every shader compiles with the reference GLSL front end, independent of the driver.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(validated_shaders ${CMAKE_CURRENT_BINARY_DIR}/validated_shaders)
file(MAKE_DIRECTORY ${validated_shaders})
function(add_shader_test test_name shader flags)
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} -DVALIDATOR=${GLSLANG_VALIDATOR} -DSHADER=${shader} "-DFLAGS=${flags}"
                   -DOUTPUT_DIR=${validated_shaders} -DTAG=${test_name} -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_shader.cmake)
endfunction()
foreach(shader IN LISTS PREVIS_SHADERS)
  get_filename_component(name "${shader}" NAME)
  add_shader_test(glslang.${name} ${shader} "")
endforeach()
foreach(name scene.frag haze.frag)
  add_shader_test(glslang.${name}.full_optics ${PROJECT_SOURCE_DIR}/shaders/${name} "-l -DFULL_OPTICS")
endforeach()
add_test(NAME no_texture_proj COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/forbid_texture_proj.cmake)

# previs::io: fixture type files (the built-in profiles, every validation error's exact message).
add_executable(fixture_type_tests FixtureTypeFileTest.cpp)
target_link_libraries(fixture_type_tests PRIVATE previs::io GTest::gtest_main)
target_compile_definitions(fixture_type_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fixture_type_tests)

# previs::io: QLC+ fixture definitions (the shared Sharpy, the mapping, every message), the Open
# Fixture Library's answer, and the fixture library's QLC+ and folder entries.
add_executable(qxf_tests QxfFileTest.cpp QxfLibraryTest.cpp)
target_link_libraries(qxf_tests PRIVATE previs::io GTest::gtest_main)
target_compile_definitions(qxf_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(qxf_tests)

# The rendered pictures of a rig (several spots, shadows, gobo rotation, prism, iris, second
# gobo wheel) against CPU computations of the same pictures (reference_projection.hpp).
add_executable(rig_render_gl_tests RigRenderGLTest.cpp)
target_link_libraries(rig_render_gl_tests PRIVATE previs::render GTest::gtest_main)
gtest_discover_tests(rig_render_gl_tests ${gl_suite_properties})

# The haze: the light the air scatters, against a CPU integral of single scattering
# (reference_air.hpp); the surfaces behind it; clear air as without haze.
add_executable(haze_gl_tests HazeGLTest.cpp)
target_link_libraries(haze_gl_tests PRIVATE previs::render previs::io GTest::gtest_main)
# Pictures for a look (test_images.hpp) go here, or to $PREVIS_TEST_IMAGES: never the work tree.
target_compile_definitions(haze_gl_tests PRIVATE PREVIS_TEST_IMAGES_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-images")
gtest_discover_tests(haze_gl_tests ${gl_suite_properties})

# A saved show reloads to the same rendering (previs::io's save and load, the renderer's pixels).
add_executable(saved_show_gl_tests SavedShowGLTest.cpp)
target_link_libraries(saved_show_gl_tests PRIVATE previs::render previs::io GTest::gtest_main)
target_compile_definitions(saved_show_gl_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(saved_show_gl_tests ${gl_suite_properties})

# previs::control: the Modbus register map from literal frames, the server over loopback on
# ephemeral ports with libmodbus's client, the stage following the network, the chases, the frame
# step every command draws through, and the console's sender on a moved clock.
add_executable(control_tests ControlTest.cpp ConsoleTest.cpp ChaseTest.cpp FrameStepTest.cpp SenderTest.cpp)
target_link_libraries(control_tests PRIVATE previs::control previs::io OpenImageIO::OpenImageIO
                      GTest::gtest_main)
target_compile_definitions(control_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(control_tests previs)
gtest_discover_tests(control_tests TEST_PREFIX "control." ${threaded_discovery} PROPERTIES LABELS threaded)

# Art-Net and sACN: the packets, their refusals and the merge of sources from literal bytes; the
# input over loopback on ephemeral ports, the console's Art-Net and sACN sender into it.
add_executable(network_tests NetworkPacketTest.cpp NetworkInputTest.cpp DmxSenderTest.cpp)
target_link_libraries(network_tests PRIVATE previs::control GTest::gtest_main)
gtest_discover_tests(network_tests TEST_PREFIX "network." ${threaded_discovery} PROPERTIES LABELS threaded)

# The Art-Net and sACN parsers and the receiver fed 200,000 mutants of a literal-packet corpus
# (deterministic: a seeded PRNG, a count, no clock); in CI under the sanitizer build as well.
add_executable(network_fuzz_tests NetworkFuzzTest.cpp)
target_link_libraries(network_fuzz_tests PRIVATE previs::control GTest::gtest_main)
gtest_discover_tests(network_fuzz_tests TEST_PREFIX "network.")

# OLA's own E1.31 sender (olad, driven through libola's client) as the console over the network.
pkg_check_modules(OLA REQUIRED IMPORTED_TARGET libola)
add_executable(ola_tests OlaLoopbackTest.cpp)
target_link_libraries(ola_tests PRIVATE previs::control PkgConfig::OLA GTest::gtest_main)
gtest_discover_tests(ola_tests TEST_PREFIX "ola." ${threaded_discovery} PROPERTIES RUN_SERIAL TRUE LABELS threaded)

# Benchmarks, not tests: run by hand (build/tests/playback_bench).
find_package(benchmark REQUIRED)
add_executable(playback_bench bench/playback_bench.cpp)
target_link_libraries(playback_bench PRIVATE previs::core benchmark::benchmark_main)
# The frame step with 1,000 fixtures each running three effects, beside it without (build/tests/effect_bench).
add_executable(effect_bench bench/effect_bench.cpp)
target_link_libraries(effect_bench PRIVATE previs::core benchmark::benchmark_main)
# Opening an MVR of 1,000 to 40,000 fixtures (build/tests/mvr_open_bench).
add_executable(mvr_open_bench bench/mvr_open_bench.cpp)
target_link_libraries(mvr_open_bench PRIVATE previs::io benchmark::benchmark_main)
target_compile_definitions(mvr_open_bench PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(mvr_open_bench PRIVATE ${PROJECT_SOURCE_DIR}/lighting/io/src)
# The .qxf importer over QLC+'s whole library (build/tests/qxf_coverage [FOLDER]).
add_executable(qxf_coverage bench/qxf_coverage.cpp)
target_link_libraries(qxf_coverage PRIVATE previs::io)

# `previs stills` and `previs replay` end to end, on the demo show with the test's own cue file:
# repeatable stills, the review page, frame k of a replay equal to --at k/fps, Ctrl-C, the errors.
# io::frame_size_problem: the memory check of --size, tested as a function too.
add_executable(cue_cli_tests CueCliTest.cpp)
target_link_libraries(cue_cli_tests PRIVATE previs::io glm::glm OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(cue_cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(cue_cli_tests previs)
add_test(NAME cue_cli COMMAND cue_cli_tests)

# `previs fixture` and the import losses the headless commands print, through the real binary;
# it builds its GDTFs with io's own zip_bytes.
add_executable(fixture_cli_tests FixtureCliTest.cpp)
target_link_libraries(fixture_cli_tests PRIVATE previs::io OpenImageIO::OpenImageIO GTest::gtest_main)
target_include_directories(fixture_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/lighting/io/src)
target_compile_definitions(fixture_cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(fixture_cli_tests previs)
add_test(NAME fixture_cli COMMAND fixture_cli_tests)

# The `previs` binary on broken files (a corrupt PNG gobo, an archive holding a member twice): one
# line on stderr. It builds its archives with io's own zip_bytes.
add_executable(files_cli_tests FilesCliTest.cpp)
target_link_libraries(files_cli_tests PRIVATE previs::io OpenImageIO::OpenImageIO GTest::gtest_main)
target_include_directories(files_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/lighting/io/src)
target_compile_definitions(files_cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(files_cli_tests previs)
add_test(NAME files_cli COMMAND files_cli_tests)

# Cameras saved with the show, through the binary: stills, render and replay --camera of a saved
# camera against the same camera in the venue file (byte-identical PNGs); the window's `save camera`
# under Xvfb.
add_executable(camera_cli_tests CameraCliTest.cpp)
target_link_libraries(camera_cli_tests PRIVATE nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(camera_cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(camera_cli_tests previs)
add_test(NAME camera_cli COMMAND camera_cli_tests --gtest_filter=-*Window*)
add_test(NAME camera_cli_window
         COMMAND xvfb-run -a -s "-screen 0 1280x720x24" $<TARGET_FILE:camera_cli_tests> --gtest_filter=*Window*)
set_tests_properties(camera_cli_window PROPERTIES ENVIRONMENT
                     "PREVIS_XVFB=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config")
# GDTF fixture types: the real files of tests/data/exchange, built archives for the refusals.
add_executable(gdtf_tests GdtfFileTest.cpp GdtfCellsTest.cpp)
target_link_libraries(gdtf_tests PRIVATE previs::io GTest::gtest_main)
target_include_directories(gdtf_tests PRIVATE ${PROJECT_SOURCE_DIR}/lighting/io/src)
target_compile_definitions(gdtf_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gdtf_tests TEST_PREFIX "io.")

# The sources against .clang-format (tests/check_format.sh names the files that differ), where
# clang-format is installed.
find_program(CLANG_FORMAT_EXECUTABLE clang-format)
if(CLANG_FORMAT_EXECUTABLE)
  add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(format PROPERTIES ENVIRONMENT "CLANG_FORMAT=${CLANG_FORMAT_EXECUTABLE}")
endif()
# The tests of the threaded parts (the Modbus server, the Art-Net and sACN input, the console's
# senders, the image saver, the network benchmark's threads, the headless start-up), label
# "threaded": what the ThreadSanitizer build (PREVIS_SANITIZE=thread ./test.sh, into build-tsan/)
# builds, through the target threaded_tests, and runs (ctest -L threaded). Discovered tests get
# their labels when ctest reads the list, so the label goes through gtest_discover_tests'
# PROPERTIES; the others here.
add_custom_target(threaded_tests)
add_dependencies(threaded_tests control_tests network_tests ola_tests image_saver_tests cli_tests)
set_property(TEST cli_bench_network cli_startup APPEND PROPERTY LABELS threaded)

# The job-engine recipes of deploy/ (label "farm"): the Slurm scripts on a single-node Slurm
# cluster started from Debian's packages (needs root; skipped, exit 77, where it cannot start),
# and the Kubernetes manifests' previs commands through previs's own option checks. They test the
# recipes, not previs's memory or threads (cue_cli runs the same replay options under the
# sanitizers), so the sanitizer builds leave them out.
if(NOT PREVIS_SANITIZE)
  add_test(NAME slurm_farm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_farm_test.sh $<TARGET_FILE:previs>
                                   ${PROJECT_SOURCE_DIR})
  # Its own daemons and all the cores for its array: alone. Its own waits end well before TIMEOUT,
  # so that its EXIT trap, not ctest's kill, stops the daemons.
  set_tests_properties(slurm_farm PROPERTIES LABELS farm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 900)
  add_test(NAME kubernetes_recipe COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes_recipe_test.py $<TARGET_FILE:previs>
                                          ${PROJECT_SOURCE_DIR})
  set_tests_properties(kubernetes_recipe PROPERTIES LABELS farm)
endif()

# The effects engine (previs::core): waveforms, shapes, phases and fades at literal times; effects
# in playback, the frame step and the programmer.
add_executable(effect_tests EffectTest.cpp EffectPlaybackTest.cpp EffectSyntaxTest.cpp)
target_link_libraries(effect_tests PRIVATE previs::core GTest::gtest_main)
gtest_discover_tests(effect_tests TEST_PREFIX "effect.")

# Cue files with effects (previs::io; no GL).
add_executable(cue_effect_file_tests CueEffectFileTest.cpp)
target_link_libraries(cue_effect_file_tests PRIVATE previs::io GTest::gtest_main)
gtest_discover_tests(cue_effect_file_tests TEST_PREFIX "io.")

# Effects through the real binary: replay --at T equals frame k, stills --at-phase.
add_executable(cue_effect_cli_tests CueEffectCliTest.cpp)
target_link_libraries(cue_effect_cli_tests PRIVATE OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_definitions(cue_effect_cli_tests PRIVATE PREVIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PREVIS_BINARY="$<TARGET_FILE:previs>")
add_dependencies(cue_effect_cli_tests previs)
add_test(NAME cue_effect_cli COMMAND cue_effect_cli_tests)

# Every suite that runs the `previs` binary (which opens a GL context): addresses and undefined
# behaviour, not leaks (see no_leak_check above). The tests added by name in this file (the
# library suites are discovered by gtest_discover_tests, and say for themselves) run the binary or
# tools that are not ours, so all of them, read from the folder's list: a new one cannot be missed
# (cli_startup was, when it was split from cli, and failed CI's leak check on Mesa's blocks).
if(PREVIS_SANITIZE)
  get_property(named_tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${named_tests} APPEND PROPERTY ENVIRONMENT "${no_leak_check}")
endif()
