cmake_minimum_required(VERSION 3.20)
project(cairn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only C++20 perception algorithms for landmark-based navigation")

# Tests, benchmarks, examples and install are ON only when cairn is the top-level project.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CAIRN_MASTER_PROJECT ON)
else()
  set(CAIRN_MASTER_PROJECT OFF)
endif()

option(CAIRN_BUILD_TESTS "Build the cairn test suite" ${CAIRN_MASTER_PROJECT})
option(CAIRN_BUILD_BENCHMARKS "Build the cairn benchmarks" ${CAIRN_MASTER_PROJECT})
option(CAIRN_BUILD_EXAMPLES "Build the examples and the cairn command-line tool" ${CAIRN_MASTER_PROJECT})
option(CAIRN_INSTALL "Generate the install target" ${CAIRN_MASTER_PROJECT})
option(CAIRN_NATIVE "Compile benchmarks and examples with -march=native" OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(cairn INTERFACE)
add_library(cairn::cairn ALIAS cairn)
target_compile_features(cairn INTERFACE cxx_std_20)
target_include_directories(cairn INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cairn INTERFACE Eigen3::Eigen)

# cairn's parallel loops run on its own thread pool (include/cairn/core/detail/thread_pool.hpp): std::thread only.
find_package(Threads REQUIRED)
target_link_libraries(cairn INTERFACE Threads::Threads)
if(DEFINED CAIRN_USE_OPENMP)
  message(STATUS "cairn: CAIRN_USE_OPENMP is ignored; cairn no longer uses OpenMP")
  unset(CAIRN_USE_OPENMP CACHE)
endif()

# Warning flags for cairn's own targets only (never on the INTERFACE target).
add_library(cairn_warnings INTERFACE)
target_compile_options(cairn_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion>)

# -march=native only for benchmark and example targets, when asked for (the release preset does).
add_library(cairn_native INTERFACE)
if(CAIRN_NATIVE)
  target_compile_options(cairn_native INTERFACE $<$<CXX_COMPILER_ID:GNU,Clang>:-march=native>)
endif()

if(CAIRN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAIRN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(CAIRN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(CAIRN_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/cairn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS cairn EXPORT cairnTargets)
  set(CAIRN_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/cairn)
  install(EXPORT cairnTargets NAMESPACE cairn:: DESTINATION ${CAIRN_CMAKE_DIR})
  configure_package_config_file(cmake/cairnConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/cairnConfig.cmake INSTALL_DESTINATION ${CAIRN_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cairnConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cairnConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/cairnConfigVersion.cmake
          DESTINATION ${CAIRN_CMAKE_DIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/cairn)
  # Build-tree export, so a consumer can point cairn_DIR at this build directory.
  export(EXPORT cairnTargets NAMESPACE cairn:: FILE ${CMAKE_CURRENT_BINARY_DIR}/cairnTargets.cmake)
endif()
