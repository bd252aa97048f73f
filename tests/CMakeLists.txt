# Unit, property and CLI tests, all run through ctest.
set(GUIDANCE_UNIT_TESTS
  test_peer_reference.cpp
  test_config.cpp
  test_steady_state.cpp
  test_dynamics.cpp
  test_batch.cpp
  test_optimizers.cpp
  test_route.cpp
  test_lane_math.cpp
  test_gain_export.cpp
  test_mariner_nonlinear.cpp
  test_mmg.cpp
  test_maneuver.cpp
  test_mmg_estimate.cpp
  test_robust.cpp
  test_penalty_window.cpp
  test_los_laws.cpp
  test_route_speeds.cpp)
if(GUIDANCE_WITH_CERES)
  list(APPEND GUIDANCE_UNIT_TESTS test_degeneracy_and_jet.cpp test_ships.cpp test_fit_nomoto.cpp)  # need ceres/jet.h
endif()
if(GUIDANCE_SANITIZE)
  # The sanitizer build (scripts/test.sh's second pass) covers what reads untrusted input and what
  # indexes memory by hand: the config parser, the route and the SIMD batch kernels and lane math.
  # The numerical tests run in the Release pass; building all of them again with ASan cost 17 of
  # the test command's 30 minutes.
  set(GUIDANCE_UNIT_TESTS test_config.cpp test_route.cpp test_batch.cpp test_lane_math.cpp)
endif()
set(existing_tests)
foreach(t IN LISTS GUIDANCE_UNIT_TESTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t})
    list(APPEND existing_tests ${t})
  endif()
endforeach()
# Catch's runner (CATCH_CONFIG_MAIN) is the largest unit of all three test binaries: compiled
# once, without optimisation (it only dispatches), and linked into each.
add_library(guidance_catch_main OBJECT main.cpp)
target_link_libraries(guidance_catch_main PRIVATE Catch2::Catch2)
target_compile_options(guidance_catch_main PRIVATE -O0)

add_executable(guidance_tests $<TARGET_OBJECTS:guidance_catch_main> ${existing_tests})
target_link_libraries(guidance_tests PRIVATE guidance::guidance Catch2::Catch2 yaml-cpp)
if(NOT GUIDANCE_SANITIZE)  # the sanitizer pass's reduced list needs neither the optimisers nor Ceres
  target_link_libraries(guidance_tests PRIVATE guidance::optimizers)
  if(GUIDANCE_WITH_CERES)
    target_link_libraries(guidance_tests PRIVATE Ceres::ceres)
  endif()
endif()
target_compile_definitions(guidance_tests PRIVATE GUIDANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Catch2's single header is most of each test unit's compile time: parse it once (main.cpp,
# which defines CATCH_CONFIG_MAIN before including it, is compiled without).
target_precompile_headers(guidance_tests PRIVATE <catch2/catch.hpp>)

# One ctest entry per source file (Catch's filenames-as-tags), so names with
# commas and brackets need no escaping and a failure points at its file.
foreach(t IN LISTS existing_tests)
  get_filename_component(stem ${t} NAME_WE)
  add_test(NAME unit.${stem} COMMAND guidance_tests "--filenames-as-tags" "[#${stem}]")
endforeach()

if(GUIDANCE_BUILD_APPS)
  add_test(NAME cli.sim-los COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_los_cli_test.sh $<TARGET_FILE:sim-los>)
  add_test(NAME cli.tune-los COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/tune_los_cli_test.sh
    $<TARGET_FILE:tune-los> $<TARGET_FILE:sim-los> ${PROJECT_SOURCE_DIR})
  add_test(NAME cli.voyage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/voyage_cli_test.sh $<TARGET_FILE:voyage>)
  add_test(NAME cli.voyage-analyse COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/voyage_analyse_cli_test.sh $<TARGET_FILE:voyage>
    ${PROJECT_SOURCE_DIR}/../shared/corpus)
  set_tests_properties(cli.voyage-analyse PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME cli.voyage-synth COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/voyage_synth_cli_test.sh $<TARGET_FILE:sim-los>
    $<TARGET_FILE:voyage> $<TARGET_FILE:fit-nomoto>)
  add_test(NAME cli.fit-nomoto COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit_nomoto_cli_test.sh
    $<TARGET_FILE:fit-nomoto> $<TARGET_FILE:sim-los>)
  add_test(NAME cli.maneuver COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/maneuver_cli_test.sh $<TARGET_FILE:maneuver>)
  add_test(NAME cli.colav COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/colav_cli_test.sh $<TARGET_FILE:colav>)
  add_test(NAME cli.colav-grid COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/colav_grid_cli_test.sh $<TARGET_FILE:colav>)
  add_test(NAME cli.colav-imazu COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/colav_imazu_cli_test.sh $<TARGET_FILE:colav>)
  set_tests_properties(cli.colav-imazu PROPERTIES TIMEOUT 120)
  # The committed reproduction report must be what the current build produces.
  add_test(NAME cli.report-fresh COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_fresh_test.sh
    $<TARGET_FILE:tune-los> $<TARGET_FILE:sim-los> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.report-fresh PROPERTIES TIMEOUT 120)
  add_test(NAME cli.routes-fresh COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/routes_fresh_test.sh
    $<TARGET_FILE:sim-los> ${PROJECT_SOURCE_DIR})
  add_test(NAME cli.outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs_cli_test.sh $<TARGET_FILE:sim-los>
    $<TARGET_FILE:tune-los> $<TARGET_FILE:voyage> $<TARGET_FILE:landscape-los> $<TARGET_FILE:bench-los> $<TARGET_FILE:los-report>)
endif()

# find_package(guidance) from an installed tree (needs the library built first).
add_test(NAME package.find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})

# Collision-avoidance geometry (libcolav): its own binary, like the voyage tests.
file(GLOB COLAV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/colav/*.cpp)
add_executable(colav_tests $<TARGET_OBJECTS:guidance_catch_main> ${COLAV_TEST_SOURCES})
target_link_libraries(colav_tests PRIVATE guidance::colav guidance::colav_sim Catch2::Catch2)
target_precompile_headers(colav_tests PRIVATE <catch2/catch.hpp>)
foreach(t IN LISTS COLAV_TEST_SOURCES)
  get_filename_component(stem ${t} NAME_WE)
  add_test(NAME colav.${stem} COMMAND colav_tests "--filenames-as-tags" "[#${stem}]")
endforeach()
# The replay page rendered by a real headless browser (skips where chromium is absent).
add_test(NAME colav.replay-render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_render_test.sh
  --from-test $<TARGET_FILE:colav_tests> --expect-colour 1f77b4 --expect-colour d62728)

# NMEA 0183 / AIS conformance tests (tests/voyage): against ../shared/corpus, which may be
# absent on a user's machine (the corpus tests then WARN and return).
file(GLOB VOYAGE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voyage/*.cpp)
if(GUIDANCE_SANITIZE)
  # The sanitizer pass covers the decoders, which read untrusted bytes (with libFuzzer after it);
  # the analysis above them (tracks, encounters, the log writer, the SQLite store) runs in the
  # Release pass: compiling it again under ASan cost the test command about six minutes.
  set(VOYAGE_TEST_SOURCES)
  foreach(t ais_conformance nmea_conformance framing_and_reassembly summary_accounting voyage_logs)
    list(APPEND VOYAGE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/voyage/test_${t}.cpp)
  endforeach()
endif()
add_executable(voyage_tests $<TARGET_OBJECTS:guidance_catch_main> ${VOYAGE_TEST_SOURCES})
target_link_libraries(voyage_tests PRIVATE guidance::voyage Catch2::Catch2 nlohmann_json::nlohmann_json)
if(NOT GUIDANCE_SANITIZE)
  target_link_libraries(voyage_tests PRIVATE guidance::voyage_analysis ${GEOGRAPHICLIB_LIBRARY})
  target_include_directories(voyage_tests PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
endif()
target_compile_definitions(voyage_tests PRIVATE GUIDANCE_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
target_precompile_headers(voyage_tests PRIVATE <catch2/catch.hpp>)
foreach(t IN LISTS VOYAGE_TEST_SOURCES)
  get_filename_component(stem ${t} NAME_WE)
  add_test(NAME voyage.${stem} COMMAND voyage_tests "--filenames-as-tags" "[#${stem}]")
endforeach()
