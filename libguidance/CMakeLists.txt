# The library: models, guidance laws, autopilot, criteria, simulation, config.
set(GUIDANCE_EMBEDDED_FILES
  coastal=${PROJECT_SOURCE_DIR}/configs/coastal.yaml
  ocean=${PROJECT_SOURCE_DIR}/configs/ocean.yaml
  peer-benchmark=${PROJECT_SOURCE_DIR}/configs/peer-benchmark.yaml
  ships/mariner=${PROJECT_SOURCE_DIR}/configs/ships/mariner.yaml
  ships/mariner-nonlinear=${PROJECT_SOURCE_DIR}/configs/ships/mariner-nonlinear.yaml
  ships/kvlcc2-l7=${PROJECT_SOURCE_DIR}/configs/ships/kvlcc2-l7.yaml
  ships/kvlcc2=${PROJECT_SOURCE_DIR}/configs/ships/kvlcc2.yaml
  ships/yang-container=${PROJECT_SOURCE_DIR}/configs/ships/yang-container.yaml
  plots/sim-los=${PROJECT_SOURCE_DIR}/plots/sim-los.gp
  plots/convergence=${PROJECT_SOURCE_DIR}/plots/convergence.gp
  plots/compare-runs=${PROJECT_SOURCE_DIR}/plots/compare-runs.gp
  plots/tradeoff=${PROJECT_SOURCE_DIR}/plots/tradeoff.gp
  plots/landscape=${PROJECT_SOURCE_DIR}/plots/landscape.gp
  plots/maneuver=${PROJECT_SOURCE_DIR}/plots/maneuver.gp
  plots/fit-nomoto=${PROJECT_SOURCE_DIR}/plots/fit-nomoto.gp
  plots/robust=${PROJECT_SOURCE_DIR}/plots/robust.gp
  plots/pareto=${PROJECT_SOURCE_DIR}/plots/pareto.gp
  plots/colav-grid=${PROJECT_SOURCE_DIR}/plots/colav-grid.gp
  plots/voyage-track=${PROJECT_SOURCE_DIR}/plots/voyage-track.gp
  plots/voyage-encounter=${PROJECT_SOURCE_DIR}/plots/voyage-encounter.gp
  plots/voyage-domain=${PROJECT_SOURCE_DIR}/plots/voyage-domain.gp)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_configs.cpp)
set(embedded_deps)
foreach(pair IN LISTS GUIDANCE_EMBEDDED_FILES)
  string(REPLACE "=" ";" kv "${pair}")
  list(GET kv 1 path)
  list(APPEND embedded_deps ${path})
endforeach()
string(REPLACE ";" "\\;" embedded_arg "${GUIDANCE_EMBEDDED_FILES}")
add_custom_command(OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_cpp} "-DFILES=${embedded_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${embedded_deps} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding configs/ as defaults")

configure_file(include/guidance/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/include/guidance/version.hpp @ONLY)

add_library(guidance
  src/config.cpp
  src/json_io.cpp
  src/batch.cpp
  src/run_report.cpp
  src/gain_export.cpp
  src/maneuver.cpp
  src/scenario_sampling.cpp
  src/ships/mmg.cpp
  src/ships/mmg_estimate.cpp
  src/simd/batch_scalar_kernel.cpp
  ${embedded_cpp})
add_library(guidance::guidance ALIAS guidance)

# The SIMD batch kernels: one unit per instruction set (AVX2, AVX-512), chosen after a run-time
# CPU check; sin/cos/atan are the lane templates of lane_math.hpp, the same as the scalar path's.
if(GUIDANCE_SIMD)
  target_sources(guidance PRIVATE src/simd/batch_avx2.cpp src/simd/batch_avx512.cpp)
  set_source_files_properties(src/simd/batch_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/simd/batch_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512dq;-mfma")
  target_compile_definitions(guidance PRIVATE GUIDANCE_SIMD=1)
else()
  target_compile_definitions(guidance PRIVATE GUIDANCE_SIMD=0)
endif()
target_include_directories(guidance PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json is in the public headers (summaries, config as JSON); OpenMP and yaml-cpp are not.
target_link_libraries(guidance
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp OpenMP::OpenMP_CXX)
target_compile_options(guidance PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(guidance PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME guidance)

install(TARGETS guidance EXPORT guidanceTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/guidance DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/include/guidance/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/guidance)
