# dyngen-bench: run time of the PUMA-600's generated, interpreted and KDL inverse dynamics.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # reads the --ops JSON file

# The committed generated code, compiled as firmware would compile it. -O2 is given explicitly:
# it follows CMake's Release -O3 on the command line and wins, so every -O2 row is at -O2 (the
# native rows are built at -O3 -march=native below).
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

# Issue #14's anchor, timed beside ours when present: the C that Pinocchio + CppADCodeGen generate
# for this arm. It is not ours: it is compiled from where it lies and never copied here. Two
# builds, C -O2 and -O3 -march=native, each under names of its own (anchor.cpp).
set(DYNGEN_ANCHOR_DIR "${PROJECT_SOURCE_DIR}/../shared/anchors/cppadcodegen-puma600" CACHE PATH
    "Pinocchio + CppADCodeGen's C for the PUMA-600, timed by dyngen-bench beside dyngen's (optional)")
set(anchor_functions rnea crba aba minv drnea daba)
set(have_anchor 1)
foreach(fn ${anchor_functions})
  if(NOT EXISTS ${DYNGEN_ANCHOR_DIR}/${fn}_forward_zero.c)
    set(have_anchor 0)
  endif()
endforeach()
set(anchor_libraries "")
if(have_anchor)
  message(STATUS "dyngen-bench: timing Pinocchio + CppADCodeGen's code from ${DYNGEN_ANCHOR_DIR}")
  foreach(build o2 native)
    set(sources "")
    foreach(fn ${anchor_functions})
      list(APPEND sources ${DYNGEN_ANCHOR_DIR}/${fn}_forward_zero.c)
    endforeach()
    add_library(dyngen_anchor_${build} STATIC ${sources})
    if(build STREQUAL "o2")
      target_compile_options(dyngen_anchor_${build} PRIVATE -O2 -w)  # their code: their warnings
    else()
      target_compile_options(dyngen_anchor_${build} PRIVATE -O3 -march=native -w)
    endif()
    foreach(fn ${anchor_functions})
      target_compile_definitions(dyngen_anchor_${build} PRIVATE ${fn}_forward_zero=dyngen_anchor_${build}_${fn})
    endforeach()
    target_link_libraries(dyngen_anchor_${build} PRIVATE m)
    list(APPEND anchor_libraries dyngen_anchor_${build})
  endforeach()
else()
  message(STATUS "dyngen-bench: no anchor code in ${DYNGEN_ANCHOR_DIR}; its rows are left out")
endif()

# The interpreted formulations and family as dyngen-bench times them: the runtime library's
# sources compiled into the bench itself, at its -O2 like the generated -O2 rows. The library
# follows the build type (-O3 in Release), and its headers declare the double instantiations
# extern, so the bench's own files do not compile them: linked to dyngen::runtime, the interpreted
# rows were -O3 code. Nothing linked into dyngen-bench may bring dyngen::runtime along
# (dyngen::urdf does): the same instantiations would then be in two places and the linker would
# keep either.
add_executable(dyngen-bench bench_main.cpp family.cpp family_native.cpp trig.cpp batch.cpp anchor.cpp summary.cpp ops.cpp alloc_count.cpp
                            ${dyngen_runtime_sources})
# -O2 for every interpreted template; NDEBUG keeps Eigen's range checks out of the timed code
# whatever the build type.
target_compile_features(dyngen-bench PRIVATE cxx_std_20)
target_compile_options(dyngen-bench PRIVATE -O2 -Wall -Wextra)
target_compile_definitions(dyngen-bench PRIVATE
  NDEBUG
  DYNGEN_DEFAULT_ROBOT="${PROJECT_SOURCE_DIR}/robots/puma600.toml"
  DYNGEN_GENERATED_DIR="${puma600_dir}"
  DYNGEN_GENERATED_RUNTIME_DIR="${puma600_runtime_dir}"
  DYNGEN_GENERATED_TRIG_DIR="${trig_dir}"
  DYNGEN_BENCHMARK_VERSION="${benchmark_VERSION}"
  DYNGEN_KDL_VERSION="${orocos_kdl_VERSION}"
  DYNGEN_HAVE_ANCHOR=${have_anchor})
# tests/kdl_chain.hpp: the KDL chain of the oracle test, shared rather than duplicated.
target_include_directories(dyngen-bench PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/tests
                           ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(dyngen-bench PRIVATE
  Eigen3::Eigen tomlplusplus::tomlplusplus dyngen_generated_puma600 dyngen_generated_trig dyngen_generated_native benchmark::benchmark fmt::fmt nlohmann_json::nlohmann_json ${orocos_kdl_LIBRARIES} ${anchor_libraries})
