cmake_minimum_required(VERSION 3.25)
project(dyngen VERSION 0.1.0 LANGUAGES C CXX)

option(DYNGEN_BUILD_TESTS "Build the test suite" ON)
option(DYNGEN_BUILD_BENCH "Build dyngen-bench" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)

add_subdirectory(runtime)
add_subdirectory(generator)

if(DYNGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
