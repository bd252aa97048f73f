cmake_minimum_required(VERSION 3.25)
project(guidance VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "LOS path-following guidance for ships under current: simulation, criteria, tuning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GUIDANCE_BUILD_TESTS "Build the unit and CLI tests" ON)
option(GUIDANCE_BUILD_APPS "Build the command-line programs" ON)
option(GUIDANCE_WITH_CERES "Build the Jet (autodiff) instantiation tests against Ceres" ON)
option(GUIDANCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(guidance_simd_default ON)
else()
  set(guidance_simd_default OFF)
endif()
option(GUIDANCE_SIMD "Build the AVX2 batch kernel (x86-64; chosen at run time when the CPU has AVX2)" ${guidance_simd_default})
option(GUIDANCE_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)

if(GUIDANCE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GUIDANCE_NATIVE)
  add_compile_options(-march=native)
endif()

# No fused multiply-add contraction in any of this project's own units (library, apps, tests):
# the scalar reference and the SIMD kernels then round identically. A directory option, not a
# usage requirement: a consumer's build keeps its own floating-point flags.
add_compile_options(-ffp-contract=off)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(libguidance)
add_subdirectory(libcolav)
add_subdirectory(libvoyage)
add_subdirectory(optimizers)
if(GUIDANCE_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  add_subdirectory(apps)
endif()
if(GUIDANCE_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  if(GUIDANCE_WITH_CERES)
    find_package(Ceres REQUIRED)
  endif()
  add_subdirectory(tests)
endif()

# Installable package: find_package(guidance) gives guidance::guidance, guidance::voyage, guidance::voyage_analysis
# and guidance::colav;
# guidance::optimizers (Ceres, NLopt) is its own export, loaded when those are found or when
# the component is asked for (find_package(guidance COMPONENTS optimizers)).
install(EXPORT guidanceTargets NAMESPACE guidance:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidance)
install(EXPORT guidanceOptimizersTargets NAMESPACE guidance:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidance)
configure_package_config_file(cmake/guidanceConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/guidanceConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidance)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/guidanceConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/guidanceConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/guidanceConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/guidance)
