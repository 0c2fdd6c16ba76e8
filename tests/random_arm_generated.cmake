# Generated code for random arms, generated at test time (issue #13): the arms of the seed
# (DYNGEN_TEST_SEED, else a fixed one) written to TOML, `dyngen generate` run on each for the
# improved N-E and the dynamics family (no Lagrange-Euler, no regressor: the test's cost), the
# code compiled with the firmware's flags into a shared object, and the checker comparing it with
# the interpreted runtime (tests/random_arm_generated.cpp).
#
# Usage: cmake -DDYNGEN=... -DCHECKER=... -DCXX=... -DWORK=... -P random_arm_generated.cmake
set(seed 20261217)
if(DEFINED ENV{DYNGEN_TEST_SEED})
  set(seed $ENV{DYNGEN_TEST_SEED})
endif()
message(STATUS "random_arm_generated: seed ${seed} (override with DYNGEN_TEST_SEED)")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

execute_process(COMMAND "${CHECKER}" write ${seed} "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE arms ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "writing the random arms: exit ${rc}: ${err}")
endif()
string(STRIP "${arms}" arms)
string(REPLACE "\n" ";" arms "${arms}")

# The firmware's flags (tests/CMakeLists.txt's strict_flags), -fPIC for the shared object; -O1
# keeps the compilation of a 10-joint arm's straight-line code short.
set(flags -std=c++17 -O1 -fPIC -shared -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti)
set(failures "")
foreach(toml ${arms})
  get_filename_component(arm ${toml} NAME_WE)
  set(out ${WORK}/${arm})
  execute_process(COMMAND "${DYNGEN}" generate ${toml} --formulation improved_newton_euler
                          --extra inertia bias forward_dynamics derivatives --out ${out} --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(APPEND failures "${arm}: dyngen generate: exit ${rc}: ${err}")
    continue()
  endif()
  file(GLOB sources ${out}/*.cpp)
  execute_process(COMMAND "${CXX}" ${flags} ${sources} -o ${out}/lib${arm}.so
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(APPEND failures "${arm}: the generated code does not compile with ${flags}:\n${err}")
    continue()
  endif()
  execute_process(COMMAND "${CHECKER}" check ${toml} ${out}/lib${arm}.so RESULT_VARIABLE rc OUTPUT_VARIABLE report
                  ERROR_VARIABLE err)
  message(STATUS "${arm}:\n${report}${err}")
  if(NOT rc EQUAL 0)
    list(APPEND failures "${arm}: the checker failed (exit ${rc}), its output above")
  endif()
endforeach()
list(LENGTH arms n)
if(NOT n EQUAL 3)
  list(APPEND failures "${n} arms written, expected 3")
endif()
if(failures)
  string(REPLACE ";" "\n  " report "${failures}")
  message(FATAL_ERROR "random_arm_generated (seed ${seed}):\n  ${report}")
endif()
