cmake_minimum_required(VERSION 3.25)
project(dyngen VERSION 0.1.0 LANGUAGES C CXX)

option(DYNGEN_BUILD_TESTS "Build the test suite" ON)
option(DYNGEN_BUILD_BENCH "Build dyngen-bench" ON)
include(GNUInstallDirs)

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

# ---- cmake --install: bin/dyngen and the package config that gives users dyngen_add_robot() ----
# Only the executable is installed (its templates are embedded); find_package(dyngen) needs none
# of the build's dependencies.
include(CMakePackageConfigHelpers)
set(DYNGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dyngen)
install(EXPORT dyngenTargets NAMESPACE dyngen:: DESTINATION ${DYNGEN_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/dyngenConfig.cmake.in ${PROJECT_BINARY_DIR}/dyngenConfig.cmake
  INSTALL_DESTINATION ${DYNGEN_INSTALL_CMAKEDIR})
# ARCH_INDEPENDENT: the package is a host tool, so a project cross-compiling for a 32-bit
# controller may use the 64-bit dyngen.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dyngenConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/dyngenConfig.cmake ${PROJECT_BINARY_DIR}/dyngenConfigVersion.cmake
  cmake/dyngen_add_robot.cmake DESTINATION ${DYNGEN_INSTALL_CMAKEDIR})
