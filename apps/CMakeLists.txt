# Command-line programs: thin shells over the library.
add_library(guidance_apps_common STATIC output_files.cpp gnuplot.cpp cli_options.cpp yaml_block.cpp input_files.cpp)
target_link_libraries(guidance_apps_common PRIVATE yaml-cpp)
target_link_libraries(guidance_apps_common PUBLIC CLI11::CLI11)
target_link_libraries(guidance_apps_common PUBLIC guidance::guidance)
target_include_directories(guidance_apps_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(sim-los sim_los_main.cpp)
target_link_libraries(sim-los PRIVATE guidance_apps_common CLI11::CLI11)
target_compile_options(sim-los PRIVATE -Wall -Wextra)
install(TARGETS sim-los RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(tune-los tune_los_main.cpp robust_report.cpp)
target_link_libraries(tune-los PRIVATE guidance_apps_common guidance::optimizers CLI11::CLI11)
target_compile_options(tune-los PRIVATE -Wall -Wextra)
install(TARGETS tune-los RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(los-report los_report_main.cpp)
target_link_libraries(los-report PRIVATE guidance_apps_common guidance::optimizers CLI11::CLI11)

add_executable(bench-los bench_los_main.cpp)
target_link_libraries(bench-los PRIVATE guidance_apps_common guidance::optimizers CLI11::CLI11 OpenMP::OpenMP_CXX)

add_executable(landscape-los landscape_los_main.cpp)
target_link_libraries(landscape-los PRIVATE guidance_apps_common guidance::optimizers CLI11::CLI11)
install(TARGETS landscape-los RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(voyage voyage_main.cpp voyage_analyse.cpp voyage_synth.cpp voyage_stats.cpp voyage_store.cpp)
target_link_libraries(voyage PRIVATE guidance_apps_common guidance::voyage guidance::voyage_analysis yaml-cpp CLI11::CLI11)
target_compile_options(voyage PRIVATE -Wall -Wextra)
install(TARGETS voyage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(maneuver maneuver_main.cpp)
target_link_libraries(maneuver PRIVATE guidance_apps_common CLI11::CLI11)
target_compile_options(maneuver PRIVATE -Wall -Wextra)
install(TARGETS maneuver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(fit-nomoto fit_nomoto_main.cpp)
target_link_libraries(fit-nomoto PRIVATE guidance_apps_common guidance::optimizers CLI11::CLI11)
target_compile_options(fit-nomoto PRIVATE -Wall -Wextra)
install(TARGETS fit-nomoto RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# colav: collision-avoidance geometry (libcolav) on the command line.
add_executable(colav colav_main.cpp colav_args.cpp colav_json.cpp colav_grid.cpp colav_imazu.cpp colav_output.cpp)
target_link_libraries(colav PRIVATE guidance_apps_common guidance::colav guidance::colav_sim yaml-cpp CLI11::CLI11)
target_compile_options(colav PRIVATE -Wall -Wextra)
install(TARGETS colav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
