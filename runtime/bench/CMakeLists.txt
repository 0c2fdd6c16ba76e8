# dyngen-bench: run time of the PUMA-600's generated, interpreted and KDL inverse dynamics.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # reads the --ops JSON file

# The committed generated code, compiled as firmware would compile it. -O2 is given explicitly:
# it follows CMake's Release -O3 on the command line and wins, so every timed path is at -O2.
set(bench_formulations lagrange_euler recursive_lagrange recursive_lagrange_3x3 newton_euler improved_newton_euler)
set(puma600_dir ${PROJECT_SOURCE_DIR}/generated/puma600)
set(puma600_runtime_dir ${PROJECT_SOURCE_DIR}/generated/runtime/puma600)  # --parameters runtime
set(puma600_sources ${puma600_runtime_dir}/puma600_improved_newton_euler_p.cpp
                    ${puma600_runtime_dir}/puma600_forward_dynamics_p.cpp)
foreach(f ${bench_formulations} regressor inertia bias forward_dynamics derivatives)
  list(APPEND puma600_sources ${puma600_dir}/puma600_${f}.cpp)
endforeach()
add_library(dyngen_generated_puma600 STATIC ${puma600_sources})
set_target_properties(dyngen_generated_puma600 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(dyngen_generated_puma600 PRIVATE
  -O2 -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
target_include_directories(dyngen_generated_puma600 PUBLIC ${puma600_dir} ${puma600_runtime_dir})

# Issue #14: the improved N-E generated with each --trig, built here by the dyngen of this build
# from a copy of robots/puma600.toml renamed puma600_libm and puma600_builtin, so that both sit
# in one binary under names of their own (trig.cpp times them).
set(trig_dir ${CMAKE_CURRENT_BINARY_DIR}/trig)
file(MAKE_DIRECTORY ${trig_dir})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/puma600.toml)
file(READ ${PROJECT_SOURCE_DIR}/robots/puma600.toml puma600_toml)
set(trig_sources "")
set(trig_includes "")
set(native_sources "")
foreach(variant libm builtin native_libm native_builtin)  # native_*: the same, built -O3 -march=native
  string(REPLACE "native_" "" trig ${variant})
  set(arm puma600_${variant})
  string(REPLACE "name = \"puma600\"" "name = \"${arm}\"" toml "${puma600_toml}")
  file(WRITE ${trig_dir}/${arm}.toml.new "${toml}")
  configure_file(${trig_dir}/${arm}.toml.new ${trig_dir}/${arm}.toml COPYONLY)  # touched only when it changes
  # Issue #11's time goals are stated at -O3 -march=native: the native builtin copy has the
  # dynamics family too (family.cpp times it beside the -O2 rows).
  set(extras none)
  set(family "")
  if(variant STREQUAL "native_builtin")
    set(extras inertia bias forward_dynamics derivatives)
    foreach(stem ${extras})
      list(APPEND family ${trig_dir}/${arm}/${arm}_${stem}.cpp)
    endforeach()
  endif()
  add_custom_command(
    OUTPUT ${trig_dir}/${arm}/${arm}_improved_newton_euler.cpp ${family} ${trig_dir}/${arm}/${arm}_dynamics.h
    COMMAND dyngen generate ${trig_dir}/${arm}.toml --formulation improved_newton_euler --extra ${extras} --trig ${trig}
            --out ${trig_dir}/${arm} --quiet
    DEPENDS dyngen ${trig_dir}/${arm}.toml
    COMMENT "Generating the PUMA-600 improved N-E with --trig ${trig}"
    VERBATIM)
  if(variant MATCHES "^native_")
    list(APPEND native_sources ${trig_dir}/${arm}/${arm}_improved_newton_euler.cpp ${family})
  else()
    list(APPEND trig_sources ${trig_dir}/${arm}/${arm}_improved_newton_euler.cpp)
  endif()
  list(APPEND trig_includes ${trig_dir}/${arm})
endforeach()
add_library(dyngen_generated_trig STATIC ${trig_sources})
set_target_properties(dyngen_generated_trig PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(dyngen_generated_trig PRIVATE
  -O2 -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
target_include_directories(dyngen_generated_trig PUBLIC ${trig_includes})
# The batches' target (issue #14): -O3 -march=native as well as -O2, for the -O3 rows of batch.cpp.
add_library(dyngen_generated_native STATIC ${native_sources})
set_target_properties(dyngen_generated_native PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(dyngen_generated_native PRIVATE
  -O3 -march=native -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
target_include_directories(dyngen_generated_native PUBLIC ${trig_includes})

add_executable(dyngen-bench bench_main.cpp family.cpp family_native.cpp trig.cpp batch.cpp summary.cpp ops.cpp alloc_count.cpp)
# -O2 for the interpreted templates too (instantiated in bench_main.cpp and family.cpp); NDEBUG keeps Eigen's
# range checks out of the timed code whatever the build type.
target_compile_options(dyngen-bench PRIVATE -O2 -Wall -Wextra)
target_compile_definitions(dyngen-bench PRIVATE
  NDEBUG
  DYNGEN_DEFAULT_ROBOT="${PROJECT_SOURCE_DIR}/robots/puma600.toml"
  DYNGEN_GENERATED_DIR="${puma600_dir}"
  DYNGEN_GENERATED_RUNTIME_DIR="${puma600_runtime_dir}"
  DYNGEN_GENERATED_TRIG_DIR="${trig_dir}"
  DYNGEN_BENCHMARK_VERSION="${benchmark_VERSION}"
  DYNGEN_KDL_VERSION="${orocos_kdl_VERSION}")
# tests/kdl_chain.hpp: the KDL chain of the oracle test, shared rather than duplicated.
target_include_directories(dyngen-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(dyngen-bench PRIVATE
  dyngen::runtime dyngen_generated_puma600 dyngen_generated_trig dyngen_generated_native benchmark::benchmark fmt::fmt nlohmann_json::nlohmann_json ${orocos_kdl_LIBRARIES})
