# A downstream project that uses guidance::guidance and the voyage analysis, not the optimisers: it
# must configure without Ceres and NLopt, and inherit no floating-point flags of ours.
cmake_minimum_required(VERSION 3.25)
project(guidance_core_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(guidance 0.1 REQUIRED)
get_target_property(opts guidance::guidance INTERFACE_COMPILE_OPTIONS)
if(opts MATCHES "fp-contract")
  message(FATAL_ERROR "guidance::guidance passes its floating-point flags to consumers: ${opts}")
endif()
add_executable(core_consumer main.cpp)
target_link_libraries(core_consumer PRIVATE guidance::guidance guidance::voyage_analysis)
