# Unit, property and CLI tests, all run through ctest.
set(GUIDANCE_UNIT_TESTS
  test_peer_reference.cpp
  test_config.cpp
  test_steady_state.cpp
  test_dynamics.cpp
  test_degeneracy_and_jet.cpp
  test_batch.cpp)
set(existing_tests)
foreach(t IN LISTS GUIDANCE_UNIT_TESTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t})
    list(APPEND existing_tests ${t})
  endif()
endforeach()
add_executable(guidance_tests main.cpp ${existing_tests})
target_link_libraries(guidance_tests PRIVATE guidance::guidance Catch2::Catch2)
if(GUIDANCE_WITH_CERES)
  target_link_libraries(guidance_tests PRIVATE Ceres::ceres)
endif()
target_compile_definitions(guidance_tests PRIVATE GUIDANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(${Catch2_DIR}/Catch.cmake OPTIONAL RESULT_VARIABLE catch_cmake)
if(catch_cmake)
  catch_discover_tests(guidance_tests)
else()
  add_test(NAME guidance_tests COMMAND guidance_tests)
endif()

if(GUIDANCE_BUILD_APPS)
  add_test(NAME cli.sim-los COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_los_cli_test.sh $<TARGET_FILE:sim-los>)
endif()

# find_package(guidance) from an installed tree (needs the library built first).
add_test(NAME package.find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
