# What a host program links: robot files and the interpreted formulations. No GiNaC here.
add_library(dyngen_runtime
  src/math.cpp
  src/robot_file.cpp
)
add_library(dyngen::runtime ALIAS dyngen_runtime)
target_include_directories(dyngen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(dyngen_runtime PUBLIC cxx_std_20)
target_compile_options(dyngen_runtime PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dyngen_runtime
  PUBLIC Eigen3::Eigen
  PRIVATE tomlplusplus::tomlplusplus)

if(DYNGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
