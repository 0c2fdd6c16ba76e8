# What a host program links: robot files and the interpreted formulations. No GiNaC here.
# (dyngen-bench compiles the same sources into itself at -O2: runtime/bench/CMakeLists.txt.)
set(dyngen_runtime_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/src/family.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/formulations.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/math.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/robot_file.cpp)
add_library(dyngen_runtime ${dyngen_runtime_sources})
add_library(dyngen::runtime ALIAS dyngen_runtime)
target_include_directories(dyngen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(dyngen_runtime PUBLIC cxx_std_20)
target_compile_options(dyngen_runtime PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dyngen_runtime
  PUBLIC Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus)

# URDF input (urdfdom; tinyxml, which urdfdom reads with, for line numbers). Kept apart so that
# a program that only reads robot files does not link them.
find_package(urdfdom REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
add_library(dyngen_urdf src/urdf_file.cpp src/urdf_xml.cpp src/urdf_off_chain.cpp src/load_robot.cpp)
add_library(dyngen::urdf ALIAS dyngen_urdf)
target_compile_options(dyngen_urdf PRIVATE -Wall -Wextra -Wpedantic)
target_include_directories(dyngen_urdf SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(dyngen_urdf PUBLIC dyngen_runtime PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML)

if(DYNGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
