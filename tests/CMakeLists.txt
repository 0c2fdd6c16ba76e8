find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# ---- interpreted formulations, robot files, oracle, physics ----
add_executable(dyngen_tests
  test_robot_file.cpp
  test_agreement.cpp
  test_grouped_parameters.cpp
  test_coriolis_matrix.cpp
  test_forward_dynamics.cpp
  test_oracle_kdl.cpp
  test_physics.cpp
  test_op_counts.cpp
  test_regressor.cpp
  test_articulated_body.cpp
  test_dynamics_family.cpp
  test_rnea_derivatives.cpp
  test_urdf_chain.cpp
  test_sincos.cpp
)
target_compile_options(dyngen_tests PRIVATE -Wall -Wextra)
target_compile_definitions(dyngen_tests PRIVATE
  DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DYNGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(dyngen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(dyngen_tests PRIVATE dyngen::runtime dyngen::urdf GTest::gtest_main ${orocos_kdl_LIBRARIES} quadmath)
gtest_discover_tests(dyngen_tests DISCOVERY_TIMEOUT 60)

# ---- the generator's passes, in process (GiNaC) ----
add_executable(dyngen_generator_tests test_base_parameters_exact.cpp test_normal_form.cpp test_schedule.cpp)
target_compile_options(dyngen_generator_tests PRIVATE -Wall -Wextra)
target_compile_definitions(dyngen_generator_tests PRIVATE DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dyngen_generator_tests PRIVATE dyngen_symbolic GTest::gtest_main)
gtest_discover_tests(dyngen_generator_tests DISCOVERY_TIMEOUT 60)

# ---- every arm in robots/, generated into the build tree with the firmware flags ----
set(strict_flags -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
# Lagrange-Euler's generated file, one straight-line function of 0.1 to 1.4 MB, is compiled at -O0
# here: at -O3 the 7-joint arms' took 80 to 113 s each (the Panda, iCub's arm; -O1 is no faster),
# 80% of all the L-E compilation, and the tests only need its numbers, which -O0 computes alike
# (no contraction differs: GCC contracts a*b+c into an FMA only when optimizing, and x86-64's
# baseline has no FMA). Its firmware-level build, -O2 with these flags, is the benchmark's and the
# Cortex-M4F test's (the PUMA-600), and every -O0 compile has all of the front end's warnings.
function(lagrange_euler_at_o0 source)
  set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS -O0)
endfunction()
set(formulations lagrange_euler recursive_lagrange recursive_lagrange_3x3 newton_euler improved_newton_euler)
set(runtime_formulations recursive_lagrange recursive_lagrange_3x3 newton_euler improved_newton_euler)
# robots/ and the test arms of tests/data/arms (prismatic first, modified DH with prismatic joints,
# one joint), which exercise what the real arms do not.
file(GLOB robot_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.toml ${CMAKE_CURRENT_SOURCE_DIR}/data/arms/*.toml)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(REGISTRY_INCLUDES "")
set(REGISTRY_ENTRIES "")
set(c99_includes "")
set(generated_libraries "")
# URDF arms: name|file|options of dyngen generate. The UR5 and the Panda are other people's files,
# read from ../shared/urdf beside the repository (never copied into it); without it they are left
# out and their tests skip.
set(urdf_arms "skew_arm|tests/data/urdf/skew_arm.urdf|--lock side_joint=0.7 --gravity 1.5,-2,-9.5")
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/urdf/ur5_robot.urdf AND EXISTS ${PROJECT_SOURCE_DIR}/../shared/urdf/panda.urdf)
  list(PREPEND urdf_arms
    "ur5|../shared/urdf/ur5_robot.urdf|"
    "panda|../shared/urdf/panda.urdf|--lock panda_finger_joint1=0 --lock panda_finger_joint2=0.02")
else()
  message(STATUS "../shared/urdf not found: the UR5 and Panda tests skip")
endif()
set(arms "")
foreach(robot_file ${robot_files})
  get_filename_component(robot ${robot_file} NAME_WE)
  file(RELATIVE_PATH robot_path ${PROJECT_SOURCE_DIR} ${robot_file})
  list(APPEND arms "${robot}|${robot_path}|")
endforeach()
list(APPEND arms ${urdf_arms})
# DYNGEN_TEST_ARMS limits the arms whose generated code the tests build (scripts/sanitize.sh builds
# a few under the sanitizers, where compiling every arm's code would take most of CI's time);
# tests of an arm left out skip, saying so. Empty: every arm.
set(runtime_family_arms puma600 mdh_prismatic)
set(runtime_family_definitions "")
set(DYNGEN_TEST_ARMS "" CACHE STRING "Arms whose generated code the tests build (empty: all)")
if(DYNGEN_TEST_ARMS)
  set(kept "")
  foreach(arm ${arms})
    string(REGEX MATCH "^[^|]*" name "${arm}")
    if(name IN_LIST DYNGEN_TEST_ARMS)
      list(APPEND kept "${arm}")
    endif()
  endforeach()
  set(arms ${kept})
endif()
foreach(arm ${arms})
  string(REGEX MATCH "^([^|]*)[|]([^|]*)[|](.*)$" matched "${arm}")
  set(robot ${CMAKE_MATCH_1})
  set(robot_path ${CMAKE_MATCH_2})
  separate_arguments(options UNIX_COMMAND "${CMAKE_MATCH_3}")
  set(robot_file ${PROJECT_SOURCE_DIR}/${robot_path})
  set(locks "")
  set(gravity "")
  foreach(o ${options})
    if(o MATCHES "^(.+)=(.+)$")
      string(APPEND locks "{\"${CMAKE_MATCH_1}\", ${CMAKE_MATCH_2}}, ")
    elseif(o MATCHES "^[-0-9.]+,[-0-9.]+,[-0-9.]+$")
      set(gravity ${o})
    endif()
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${robot})
  set(sources "")
  foreach(f ${formulations} regressor inertia bias forward_dynamics derivatives)
    list(APPEND sources ${out}/${robot}_${f}.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${sources} ${out}/${robot}_dynamics.h
    COMMAND dyngen generate ${robot_file} ${options} --out ${out} --quiet
    DEPENDS dyngen ${robot_file}
    COMMENT "Generating ${robot}"
    VERBATIM)
  # The same with the parameters an argument (--parameters runtime), for every formulation but
  # Lagrange-Euler, whose runtime-parameter code (0.5-1.4 MB an arm) would double the build.
  set(runtime_sources "")
  set(runtime_options "")
  foreach(f ${runtime_formulations})
    list(APPEND runtime_sources ${out}/${robot}_${f}_p.cpp)
    list(APPEND runtime_options --formulation ${f})
  endforeach()
  # The whole family with runtime parameters, as `dyngen generate --parameters runtime` gives it by
  # default, for two arms that between them have both conventions and a prismatic joint
  # (test_generated_family.cpp); the others only the forward dynamics, to keep the build short.
  if(robot IN_LIST runtime_family_arms)
    set(runtime_extras inertia bias forward_dynamics derivatives)
  else()
    set(runtime_extras forward_dynamics)
  endif()
  foreach(e ${runtime_extras})
    list(APPEND runtime_sources ${out}/${robot}_${e}_p.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${runtime_sources} ${out}/${robot}_dynamics_p.h
    COMMAND dyngen generate ${robot_file} ${options} --parameters runtime ${runtime_options} --extra ${runtime_extras}
            --out ${out} --quiet
    DEPENDS dyngen ${robot_file} ${sources}
    COMMENT "Generating ${robot} with runtime parameters"
    VERBATIM)
  list(APPEND sources ${runtime_sources})
  add_library(generated_${robot} STATIC ${sources})
  if(robot IN_LIST runtime_family_arms)
    string(TOUPPER ${robot} upper)
    list(APPEND runtime_family_definitions DYNGEN_RUNTIME_FAMILY_${upper})
  endif()
  set_target_properties(generated_${robot} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(generated_${robot} PRIVATE ${strict_flags})
  target_include_directories(generated_${robot} PUBLIC ${out})
  lagrange_euler_at_o0(${out}/${robot}_lagrange_euler.cpp)
  list(APPEND generated_libraries generated_${robot})
  string(APPEND REGISTRY_INCLUDES "#include \"${robot}_dynamics.h\"\n#include \"${robot}_dynamics_p.h\"\n")
  string(APPEND c99_includes "#include \"${robot}_dynamics.h\"\n#include \"${robot}_dynamics_p.h\"\n")
  set(d "")
  set(fl "")
  set(dsc "")
  set(flsc "")
  set(dp "")
  set(flp "")
  set(db "")
  set(flb "")
  set(dpb "")
  set(flpb "")
  foreach(f ${formulations})
    string(APPEND db "${robot}_${f}_tau_batch, ")
    string(APPEND flb "${robot}_${f}_tau_batch_f, ")
    string(APPEND d "${robot}_${f}_tau, ")
    string(APPEND fl "${robot}_${f}_tau_f, ")
    string(APPEND dsc "${robot}_${f}_tau_sc, ")
    string(APPEND flsc "${robot}_${f}_tau_sc_f, ")
    if(f IN_LIST runtime_formulations)
      string(APPEND dp "${robot}_${f}_tau_p, ")
      string(APPEND flp "${robot}_${f}_tau_p_f, ")
      string(APPEND dpb "${robot}_${f}_tau_p_batch, ")
      string(APPEND flpb "${robot}_${f}_tau_p_batch_f, ")
    else()
      string(APPEND dp "nullptr, ")
      string(APPEND flp "nullptr, ")
      string(APPEND dpb "nullptr, ")
      string(APPEND flpb "nullptr, ")
    endif()
  endforeach()
  foreach(t "" "_f")
    string(APPEND REGISTRY_ENTRIES_${robot}${t}
      "{{${d}}, {${dsc}}, ${robot}_lagrange_euler_inertia_matrix${t}, ${robot}_lagrange_euler_coriolis_centrifugal${t},\n"
      "        ${robot}_lagrange_euler_coriolis_matrix${t}, ${robot}_lagrange_euler_gravity${t},\n"
      "        ${robot}_inertia_matrix${t}, ${robot}_inverse_inertia_matrix${t}, ${robot}_coriolis_centrifugal${t},\n"
      "        ${robot}_coriolis_matrix${t}, ${robot}_gravity${t}, ${robot}_forward_dynamics${t},\n"
      "        ${robot}_inverse_dynamics_derivatives${t}, ${robot}_forward_dynamics_derivatives${t},\n"
      "        ${robot}_regressor${t}, ${robot}_base_regressor${t}, ${robot}_base_parameters${t},\n"
      "        ${robot}_parameters${t}, {${dp}}, ${robot}_forward_dynamics_p${t},\n"
      "        {${db}}, ${robot}_forward_dynamics_batch${t},\n"
      "        ${robot}_inverse_dynamics_derivatives_batch${t}, {${dpb}}, ${robot}_forward_dynamics_p_batch${t}}")
    set(db "${flb}")
    set(dpb "${flpb}")
    set(d "${fl}")
    set(dsc "${flsc}")
    set(dp "${flp}")
  endforeach()
  string(TOUPPER ${robot} macro)
  string(APPEND REGISTRY_ENTRIES
    "      {\"${robot}\", \"${robot_path}\", {${locks}}, {${gravity}}, ${macro}_PARAMETERS, ${macro}_BASE_PARAMETERS,\n"
    "       ${REGISTRY_ENTRIES_${robot}},\n"
    "       ${REGISTRY_ENTRIES_${robot}_f}},\n")
endforeach()
configure_file(generated_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated_registry.cpp @ONLY)

# ---- issue #14: --trig builtin against --trig libm (test_generated_trig.cpp) ----
# The improved N-E and the forward dynamics of two arms (revolute; modified DH with prismatic
# joints), generated with each --trig under names of their own (the robot file copied as
# <arm>_libm and <arm>_builtin), so that both link into one test binary. Built whatever
# DYNGEN_TEST_ARMS says: the comparison is the point of the test, and they are small.
set(trig_arms "puma600|robots/puma600.toml" "mdh_prismatic|tests/data/arms/mdh_prismatic.toml")
set(trig_libraries "")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/trig)
foreach(entry ${trig_arms})
  string(REGEX MATCH "^([^|]*)[|](.*)$" matched "${entry}")
  set(arm ${CMAKE_MATCH_1})
  set(arm_file ${PROJECT_SOURCE_DIR}/${CMAKE_MATCH_2})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${arm_file})
  file(READ ${arm_file} toml)
  foreach(trig libm builtin)
    set(name ${arm}_${trig})
    set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${name})
    set(toml_file ${CMAKE_CURRENT_BINARY_DIR}/trig/${name}.toml)
    string(REPLACE "name = \"${arm}\"" "name = \"${name}\"" renamed "${toml}")
    file(WRITE ${toml_file}.new "${renamed}")
    configure_file(${toml_file}.new ${toml_file} COPYONLY)  # touched only when it changes
    add_custom_command(
      OUTPUT ${out}/${name}_improved_newton_euler.cpp ${out}/${name}_forward_dynamics.cpp ${out}/${name}_dynamics.h
      COMMAND dyngen generate ${toml_file} --formulation improved_newton_euler --extra forward_dynamics --trig ${trig}
              --out ${out} --quiet
      DEPENDS dyngen ${toml_file}
      COMMENT "Generating ${arm} with --trig ${trig}"
      VERBATIM)
    add_library(generated_trig_${name} STATIC ${out}/${name}_improved_newton_euler.cpp ${out}/${name}_forward_dynamics.cpp)
    set_target_properties(generated_trig_${name} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
    target_compile_options(generated_trig_${name} PRIVATE ${strict_flags})
    target_include_directories(generated_trig_${name} PUBLIC ${out})
    list(APPEND trig_libraries generated_trig_${name})
  endforeach()
endforeach()
# The same builtin code once more, compiled with -mfma: the kernel then takes its FMA reduction
# (sincos.hpp, by __FP_FAST_FMA), as it does at -march=native and on the Cortex-M4F. x86-64 only;
# the test skips on a CPU without FMA.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mfma DYNGEN_HAVE_MFMA)
set(trig_fma_definitions "")
if(DYNGEN_HAVE_MFMA AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(name puma600_builtin_fma)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${name})
  set(toml_file ${CMAKE_CURRENT_BINARY_DIR}/trig/${name}.toml)
  file(READ ${PROJECT_SOURCE_DIR}/robots/puma600.toml toml)
  string(REPLACE "name = \"puma600\"" "name = \"${name}\"" renamed "${toml}")
  file(WRITE ${toml_file}.new "${renamed}")
  configure_file(${toml_file}.new ${toml_file} COPYONLY)
  add_custom_command(
    OUTPUT ${out}/${name}_improved_newton_euler.cpp ${out}/${name}_forward_dynamics.cpp ${out}/${name}_dynamics.h
    COMMAND dyngen generate ${toml_file} --formulation improved_newton_euler --extra forward_dynamics --trig builtin
            --out ${out} --quiet
    DEPENDS dyngen ${toml_file}
    COMMENT "Generating puma600 with --trig builtin, for -mfma"
    VERBATIM)
  add_library(generated_trig_${name} STATIC ${out}/${name}_improved_newton_euler.cpp ${out}/${name}_forward_dynamics.cpp)
  set_target_properties(generated_trig_${name} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(generated_trig_${name} PRIVATE ${strict_flags} -mfma)
  target_include_directories(generated_trig_${name} PUBLIC ${out})
  list(APPEND trig_libraries generated_trig_${name})
  set(trig_fma_definitions DYNGEN_TRIG_FMA)
endif()

# The generated header must also be valid C99.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/c99_headers.c.in "${c99_includes}int dyngen_c99_headers_compile;\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/c99_headers.c.in ${CMAKE_CURRENT_BINARY_DIR}/c99_headers.c COPYONLY)
add_library(c99_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/c99_headers.c)
set_target_properties(c99_headers PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(c99_headers PRIVATE -Wall -Wextra -Wpedantic -Werror)
foreach(lib ${generated_libraries})
  target_include_directories(c99_headers PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
  add_dependencies(c99_headers ${lib})
endforeach()

find_package(urdfdom REQUIRED)
add_executable(dyngen_generated_tests test_generated.cpp test_generated_family.cpp test_emitted_ops.cpp test_urdf.cpp test_corke_puma560.cpp
  test_generated_trig.cpp test_generated_batch.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated_registry.cpp
  $<TARGET_OBJECTS:c99_headers>)
target_compile_options(dyngen_generated_tests PRIVATE -Wall -Wextra)
if(DYNGEN_TEST_ARMS)  # tests of the arms left out skip; otherwise a missing arm fails
  target_compile_definitions(dyngen_generated_tests PRIVATE DYNGEN_TEST_ARMS_LIMITED)
endif()
target_compile_definitions(dyngen_generated_tests PRIVATE ${runtime_family_definitions})
target_compile_definitions(dyngen_generated_tests PRIVATE ${trig_fma_definitions})
target_compile_definitions(dyngen_generated_tests PRIVATE DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DYNGEN_GENERATED_DIR="${CMAKE_CURRENT_BINARY_DIR}/generated" DYNGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(dyngen_generated_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(dyngen_generated_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(dyngen_generated_tests PRIVATE dyngen::urdf ${generated_libraries} ${trig_libraries} GTest::gtest_main
  ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
gtest_discover_tests(dyngen_generated_tests DISCOVERY_TIMEOUT 60)

# ---- the generator's output: committed copy, determinism; the command line ----
add_test(NAME generated_matches_committed_and_is_deterministic
  COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/drift -P ${CMAKE_CURRENT_SOURCE_DIR}/drift.cmake)
# Under scripts/sanitize.sh (build type Sanitize) the switches' output is generated, by dyngen
# under ASan, but not compiled: whether the code is firmware-clean is the plain build's question,
# which this test asks there (the compiles were 25 s of the test's 337 s under the sanitizers).
if(CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(compile_switches OFF)
else()
  set(compile_switches ON)
endif()
add_test(NAME command_line
  COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DSOURCE=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
          -DVERSION=${PROJECT_VERSION} -DGINAC_VERSION=${GINAC_VERSION} -DCOMPILE_SWITCHES=${compile_switches}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line.cmake)
add_test(NAME command_line_urdf
  COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_urdf -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line_urdf.cmake)

# ---- the README's published numbers: every marker block equals what docs/ makes of it (no build) ----
add_test(NAME readme_numbers
  COMMAND ${CMAKE_COMMAND} -DCHECK=ON -DSOURCE=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/scripts/readme_tables.cmake)

# ---- the installed package: find_package(dyngen), dyngen_add_robot(), examples/controller ----
add_test(NAME package
  COMMAND ${CMAKE_COMMAND} -DDYNGEN_BUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package "-DGENERATOR=${CMAKE_GENERATOR}"
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/package.cmake)
set_tests_properties(package PROPERTIES TIMEOUT 600)

# ---- the float twins on a Cortex-M4F: cross-compiled, run under QEMU (mps2-an386, semihosting),
# compared with the double results; firmware/. Skipped when the cross tools are absent. ----
find_program(ARM_GXX arm-none-eabi-g++)
find_program(QEMU_ARM qemu-system-arm)
# DYNGEN: the test generates the arm with --trig libm for the image's main build (the libm columns),
# and again as the default makes it (--trig builtin), float only, but Lagrange-Euler, whose every object it checks for
# software double and whose improved N-E and family it runs and counts beside libm's. GENERATED
# then feeds only the host reference (the double results).
add_test(NAME firmware_cortex_m4f
  COMMAND ${CMAKE_COMMAND} -DARM_GXX=${ARM_GXX} -DQEMU=${QEMU_ARM} -DHOST_CXX=${CMAKE_CXX_COMPILER}
          -DGENERATED=${CMAKE_CURRENT_BINARY_DIR}/generated/puma600 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/firmware
          -DDYNGEN=$<TARGET_FILE:dyngen>
          -P ${PROJECT_SOURCE_DIR}/firmware/run_firmware_test.cmake)
# The script prints this line, and succeeds, only when a tool is missing.
set_tests_properties(firmware_cortex_m4f PROPERTIES SKIP_REGULAR_EXPRESSION "dyngen firmware test SKIPPED"
                     TIMEOUT 1800)
include(${CMAKE_CURRENT_SOURCE_DIR}/urdf_corpus.cmake)

# ---- issue #13: dyngen ops, text and JSON, against the generated code of the same arms ----
# 20 s of CPU in the plain build, most of it `dyngen ops` generating every formulation twelve
# times; not under scripts/sanitize.sh (build type Sanitize), where ASan multiplies that and the
# generator's passes run in the other tests.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  add_test(NAME command_line_ops
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DSOURCE=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_ops -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line_ops.cmake)
endif()

# ---- issue #13: generated code for random arms, generated at test time (DYNGEN_TEST_SEED) ----
# Not under scripts/sanitize.sh (its build type Sanitize): there dyngen runs under ASan, which
# makes generating the 10-joint arm's derivatives several minutes; the generator's code paths run
# there in the registered arms, and the checker's comparisons are those of test_generated_family.
# (Nor is the checker built there: it would compile for a test that does not run.)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  add_executable(random_arm_generated random_arm_generated.cpp)
  target_compile_options(random_arm_generated PRIVATE -Wall -Wextra)
  target_compile_definitions(random_arm_generated PRIVATE DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(random_arm_generated PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(random_arm_generated PRIVATE dyngen::runtime dyngen::urdf GTest::gtest ${CMAKE_DL_LIBS})
  add_test(NAME random_arm_generated
    COMMAND ${CMAKE_COMMAND} -DDYNGEN=$<TARGET_FILE:dyngen> -DCHECKER=$<TARGET_FILE:random_arm_generated>
            -DCXX=${CMAKE_CXX_COMPILER} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/random_arms
            -P ${CMAKE_CURRENT_SOURCE_DIR}/random_arm_generated.cmake)
  set_tests_properties(random_arm_generated PROPERTIES TIMEOUT 600)
endif()

# ---- issue #13: NaN, +-inf and singular configurations (test_nonfinite.cpp): the generated code
# of the PUMA-600 and of skew_arm (built above), and of the PUMA-600 with massless wrist links,
# generated here (the improved N-E and the family only: its D is singular at q5 = 0). Built when
# both registered arms are (scripts/sanitize.sh keeps them). ----
if(TARGET generated_puma600 AND TARGET generated_skew_arm)
  set(wrist_file ${CMAKE_CURRENT_SOURCE_DIR}/data/singular/puma600_massless_wrist.toml)
  set(wrist_out ${CMAKE_CURRENT_BINARY_DIR}/generated/puma600_massless_wrist)
  set(wrist_sources "")
  foreach(f improved_newton_euler inertia bias forward_dynamics derivatives)
    list(APPEND wrist_sources ${wrist_out}/puma600_massless_wrist_${f}.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${wrist_sources} ${wrist_out}/puma600_massless_wrist_dynamics.h
    COMMAND dyngen generate ${wrist_file} --formulation improved_newton_euler
            --extra inertia bias forward_dynamics derivatives --out ${wrist_out} --quiet
    DEPENDS dyngen ${wrist_file}
    COMMENT "Generating puma600_massless_wrist"
    VERBATIM)
  add_library(generated_puma600_massless_wrist STATIC ${wrist_sources})
  set_target_properties(generated_puma600_massless_wrist PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(generated_puma600_massless_wrist PRIVATE ${strict_flags})
  target_include_directories(generated_puma600_massless_wrist PUBLIC ${wrist_out})
  add_executable(dyngen_nonfinite_tests test_nonfinite.cpp)
  target_compile_options(dyngen_nonfinite_tests PRIVATE -Wall -Wextra)
  target_compile_definitions(dyngen_nonfinite_tests PRIVATE DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DYNGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_include_directories(dyngen_nonfinite_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(dyngen_nonfinite_tests PRIVATE dyngen::runtime dyngen::urdf generated_puma600 generated_skew_arm
    generated_puma600_massless_wrist GTest::gtest_main)
  gtest_discover_tests(dyngen_nonfinite_tests DISCOVERY_TIMEOUT 60)
endif()

# A fresh build directory has no timings of an earlier run, so ctest -j would start the tests in
# the order of this file, and one of the long script tests, started last, would run alone at the
# end. COST starts them first: about their seconds in the slower of the two builds that run them
# (plain, or scripts/sanitize.sh); ctest orders by the number only.
foreach(entry "generated_matches_committed_and_is_deterministic|175" "command_line|340" "firmware_cortex_m4f|110"
              "random_arm_generated|66" "command_line_ops|42" "package|93" "command_line_urdf|20")
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endif()
endforeach()
