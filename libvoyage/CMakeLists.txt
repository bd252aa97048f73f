# Voyage data (seed 002): NMEA 0183 framing and sentences, AIS reassembly and messages. Its own
# library (namespace voyage) with no dependency beyond the standard library, so the fuzz build
# (clang, libFuzzer) compiles just these files and the guidance library knows nothing of it.
add_library(guidance_voyage
  src/nmea_frame.cpp
  src/nmea_sentences.cpp
  src/ais_bits.cpp
  src/ais_message.cpp
  src/ais_met_hydro.cpp
  src/voyage_decoder.cpp
  src/json_lines_writer.cpp)
add_library(guidance::voyage ALIAS guidance_voyage)
target_include_directories(guidance_voyage PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(guidance_voyage PUBLIC cxx_std_20)
target_compile_options(guidance_voyage PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(guidance_voyage PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME voyage)
install(TARGETS guidance_voyage EXPORT guidanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/voyage DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")

# Voyage analysis (seed 002): observations on one clock, tracks in a local tangent plane
# (GeographicLib, Debian libgeographiclib-dev: geodesy not written by hand), encounters with the
# avoidance manoeuvre in each, NDCPA/NTCPA statistics and the outputs of `voyage analyse`. Apart
# from the decoders, so that the fuzz build still compiles those alone.
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
# SQLite (Debian libsqlite3-dev) for `voyage decode --sqlite`: transactions and indices we would not write.
find_package(SQLite3 REQUIRED)
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
add_library(guidance_voyage_analysis STATIC
  src/analysis/ais_spill.cpp
  src/analysis/temp_file.cpp
  src/analysis/track_feature_spool.cpp
  src/analysis/observations.cpp
  src/analysis/tracks.cpp
  src/analysis/encounters.cpp
  src/analysis/analysis_outputs.cpp
  src/analysis/fleet_statistics.cpp
  src/synth/vdr_writer.cpp
  src/store/observation_store.cpp)
add_library(guidance::voyage_analysis ALIAS guidance_voyage_analysis)
target_include_directories(guidance_voyage_analysis PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(guidance_voyage_analysis
  PUBLIC guidance::voyage guidance::colav nlohmann_json::nlohmann_json SQLite::SQLite3
  PRIVATE ${GEOGRAPHICLIB_LIBRARY} OpenMP::OpenMP_CXX)
target_compile_options(guidance_voyage_analysis PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(guidance_voyage_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME voyage_analysis)
# Installed with the package (issue 13): the static library records GeographicLib (private, link
# only) by the path found here and SQLite through CMake's FindSQLite3 (guidanceConfig.cmake finds it).
install(TARGETS guidance_voyage_analysis EXPORT guidanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
