# The installed package as a user sees it: cmake --install a dyngen build into a scratch prefix,
# build examples/controller against it with the firmware flags and run it; then check that the
# generated sources follow the robot file and the generator, that an unchanged tree rebuilds
# nothing, that two copies of a project in different directories generate identical files, and
# that dyngen_add_robot's argument errors read well.
# Usage: cmake -DDYNGEN_BUILD=<dyngen build tree> -DSOURCE=<repo> -DWORK=<scratch dir>
#              [-DGENERATOR=<cmake generator>] [-DCXX=<C++ compiler>] -P package.cmake
cmake_minimum_required(VERSION 3.25)  # policies: quoted if() arguments are not variables
foreach(v DYNGEN_BUILD SOURCE WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "usage: cmake -DDYNGEN_BUILD=... -DSOURCE=... -DWORK=... -P package.cmake (${v} missing)")
  endif()
endforeach()
set(prefix "${WORK}/prefix")
set(build "${WORK}/controller")
set(robot "${WORK}/robot/puma600.toml")  # a copy: the test touches it
set(header "${build}/puma600_dynamics_generated/puma600_dynamics.h")
set(library "${build}/libpuma600_dynamics.a")
set(program "${build}/controller")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/robot")
file(COPY_FILE "${SOURCE}/robots/puma600.toml" "${robot}")

# run(<step> <command>...): runs the command, fails the test with its output if it fails, and
# leaves stdout and stderr in `output`, whitespace runs squeezed to one space.
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}")
  endif()
  string(REGEX REPLACE "[ \t\r\n]+" " " out "${out}")
  set(output "${out}" PARENT_SCOPE)
endfunction()

function(mtimes var)
  set(times "")
  foreach(f ${header} ${library} ${program})
    file(TIMESTAMP "${f}" t "%s.%f")
    list(APPEND times "${t}")
  endforeach()
  set(${var} "${times}" PARENT_SCOPE)
endfunction()

# ---- install: bin/dyngen and lib/cmake/dyngen, nothing else ----
run("cmake --install ${DYNGEN_BUILD}" "${CMAKE_COMMAND}" --install "${DYNGEN_BUILD}" --prefix "${prefix}")
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
list(SORT installed)
string(REGEX REPLACE "lib[^;/]*/cmake/dyngen/" "LIBDIR/cmake/dyngen/" installed_names "${installed}")
set(expected bin/dyngen LIBDIR/cmake/dyngen/dyngenConfig.cmake LIBDIR/cmake/dyngen/dyngenConfigVersion.cmake
    LIBDIR/cmake/dyngen/dyngenTargets-release.cmake LIBDIR/cmake/dyngen/dyngenTargets.cmake
    LIBDIR/cmake/dyngen/dyngen_add_robot.cmake)
list(FILTER installed_names EXCLUDE REGEX "dyngenTargets-[a-z]+\\.cmake$")  # one per build type
list(FILTER expected EXCLUDE REGEX "dyngenTargets-[a-z]+\\.cmake$")
if(NOT installed_names STREQUAL expected)
  message(FATAL_ERROR "cmake --install put [${installed}] in the prefix, expected [${expected}]")
endif()

# ---- the example, as a user builds it ----
set(toolchain_options "")  # this build's generator and compiler, for every project configured here
if(GENERATOR)
  list(APPEND toolchain_options -G "${GENERATOR}")
endif()
if(CXX)
  list(APPEND toolchain_options -DCMAKE_CXX_COMPILER=${CXX})
endif()
set(configure_options -DCMAKE_PREFIX_PATH=${prefix} -DPUMA600_ROBOT_FILE=${robot}
    "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Werror -fno-exceptions -fno-rtti" ${toolchain_options})
run("configuring examples/controller"
    "${CMAKE_COMMAND}" -S "${SOURCE}/examples/controller" -B "${build}" ${configure_options})
file(STRINGS "${build}/CMakeCache.txt" found REGEX "^dyngen_DIR:")
if(NOT found MATCHES "^dyngen_DIR:PATH=${prefix}/")
  message(FATAL_ERROR "find_package(dyngen) found [${found}], not the package in ${prefix}")
endif()
run("building examples/controller" "${CMAKE_COMMAND}" --build "${build}")
if(NOT output MATCHES "dyngen: generating puma600_dynamics")
  message(FATAL_ERROR "the first build did not generate:\n${output}")
endif()
run("running the controller" "${program}")
message(STATUS "controller: ${output}")

# ---- rebuilds: the robot file changed, nothing changed, the generator changed ----
foreach(step IN ITEMS "robot file" "nothing" "generator")
  mtimes(before)
  if(step STREQUAL "robot file")
    file(TOUCH "${robot}")
  elseif(step STREQUAL "generator")
    file(TOUCH "${prefix}/bin/dyngen")
  endif()
  run("rebuilding (${step})" "${CMAKE_COMMAND}" --build "${build}")
  mtimes(after)
  list(GET before 0 header_before)
  list(GET after 0 header_after)
  if(step STREQUAL "nothing")
    if(NOT before STREQUAL after OR output MATCHES "dyngen: generating|Building CXX|Linking CXX|Configuring")
      message(FATAL_ERROR "a rebuild without changes did something (header, library, program "
                          "modified at [${before}], then [${after}]):\n${output}")
    endif()
  elseif(header_after STREQUAL header_before OR NOT output MATCHES "dyngen: generating puma600_dynamics")
    message(FATAL_ERROR "touching the ${step} did not regenerate (header modified at ${header_before}, "
                        "then ${header_after}):\n${output}")
  endif()
endforeach()
run("running the rebuilt controller" "${program}")

# ---- provenance: two checkouts of one project, at different depths, generate the same bytes ----
set(copies "${WORK}/checkout1/arm" "${WORK}/checkout2/deeper/arm")
foreach(copy IN LISTS copies)
  file(MAKE_DIRECTORY "${copy}/robots")
  file(COPY_FILE "${SOURCE}/tests/data/arms/one_joint.toml" "${copy}/robots/one_joint.toml")
  file(WRITE "${copy}/CMakeLists.txt"
       "cmake_minimum_required(VERSION 3.16)\nproject(arm LANGUAGES CXX)\nfind_package(dyngen REQUIRED)\n"
       "dyngen_add_robot(TARGET arm ROBOT robots/one_joint.toml FORMULATIONS improved_newton_euler EXTRAS none "
       "SCALAR double)\n")
  run("configuring ${copy}" "${CMAKE_COMMAND}" -S "${copy}" -B "${copy}/build" -DCMAKE_PREFIX_PATH=${prefix}
      ${toolchain_options})
  run("building ${copy}" "${CMAKE_COMMAND}" --build "${copy}/build")
endforeach()
list(GET copies 0 first)
list(GET copies 1 second)
file(GLOB generated RELATIVE "${first}/build/arm_generated" "${first}/build/arm_generated/*")
if(NOT generated STREQUAL "one_joint_dynamics.h;one_joint_improved_newton_euler.cpp")
  message(FATAL_ERROR "dyngen_add_robot(arm) generated [${generated}]")
endif()
foreach(name IN LISTS generated)
  file(READ "${first}/build/arm_generated/${name}" text1)
  file(READ "${second}/build/arm_generated/${name}" text2)
  string(FIND "${text1}" "${WORK}" absolute)
  if(NOT text1 STREQUAL text2 OR NOT absolute EQUAL -1 OR NOT text1 MATCHES "source +robots/one_joint.toml ")
    message(FATAL_ERROR "${name} differs between ${first} and ${second}, or names an absolute path, or not "
                        "robots/one_joint.toml as its source:\n${text1}")
  endif()
endforeach()

# ---- dyngen_add_robot's argument errors ----
set(cases
  "TARGET x SCALAR double|ROBOT <robot file> is required"
  "ROBOT ${robot}|TARGET <library name> is required"
  "TARGET x ROBOT ${WORK}/robot/nonexistent.toml|dyngen_add_robot(x): robot file ${WORK}/robot/nonexistent.toml not found"
  "TARGET x ROBOT ${robot} SCALAR half|SCALAR must be double, float or both, not 'half'"
  "TARGET x ROBOT ${robot} SCALAR|no value given for SCALAR"
  "TARGET x ROBOT ${robot} FORMULATIONS lagrange|unknown formulation 'lagrange'"
  "TARGET x ROBOT ${robot} OPTIONS --strict|triangle inequality")  # OPTIONS reach dyngen
set(i 0)
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 call)
  list(GET case 1 expected)
  math(EXPR i "${i} + 1")
  file(WRITE "${WORK}/bad${i}/CMakeLists.txt"
       "cmake_minimum_required(VERSION 3.16)\nproject(bad NONE)\nfind_package(dyngen REQUIRED)\n"
       "dyngen_add_robot(${call})\n")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${WORK}/bad${i}" -B "${WORK}/bad${i}/build"
                          "-DCMAKE_PREFIX_PATH=${prefix}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(REGEX REPLACE "[ \t\r\n]+" " " out "${out}")
  string(FIND "${out}" "${expected}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "dyngen_add_robot(${call}) should fail with \"${expected}\" (exit ${rc}):\n${out}")
  endif()
endforeach()
message(STATUS "installed package: example built with the firmware flags and run; regenerated on "
               "robot file and generator changes, nothing on a no-op rebuild; two checkouts generate the same "
               "bytes; ${i} argument errors checked")
