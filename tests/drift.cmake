# generated/ must be exactly what the generator makes of robots/, and the generator must be
# deterministic; no emitted constant may be beyond 1e15 or below 1e-15 in magnitude unless the
# robot file has such a number (issue #12: such constants are GiNaC's contents left beside their
# reciprocals, and float cannot hold them). The same for test arms made to provoke that
# (tests/data/urdf/awkward_arm.urdf), which have no committed copy.
# Usage: cmake -DDYNGEN=<dyngen> -DSOURCE=<repo> -DWORK=<scratch dir> -P drift.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/first" "${WORK}/second")
file(GLOB robots RELATIVE "${SOURCE}" "${SOURCE}/robots/*.toml")
set(failures "")

# Literals of magnitude > 1e15 or < 1e-15 as literal() prints them (shortest round trip, ".0"
# appended to integers, "f" to floats): an exponent of 16 or more, 15 with digits after the
# point, 16 or more digits before the point; or an exponent of -16 or less.
set(extreme_literal "([0-9]e\\+(1[6-9]|[2-9][0-9]|[0-9][0-9][0-9])|([^0-9.][2-9]|[0-9]\\.[0-9]+)e\\+15|[0-9]e-(1[6-9]|[2-9][0-9]|[0-9][0-9][0-9])|[^0-9A-Za-z_.][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9]+\\.[0-9])")
# Only the large ones (> 1e15): a test arm whose rotations are not exactly orthogonal (rpy 1.5708,
# cos = -3.7e-6) has genuine tiny terms in exact arithmetic (a product of three such cosines is
# 5e-17); what must never be is a content too large for float.
set(large_literal "([0-9]e\\+(1[6-9]|[2-9][0-9]|[0-9][0-9][0-9])|([^0-9.][2-9]|[0-9]\\.[0-9]+)e\\+15|[^0-9A-Za-z_.][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9][0-9]+\\.[0-9])")
# Appends to `failures` each line of the files in dir that has a literal matching `pattern`,
# unless the robot file itself has one (then that arm is only reported).
function(check_constants dir robot pattern)
  file(STRINGS "${SOURCE}/${robot}" own REGEX "${pattern}")
  if(own)
    message(STATUS "${robot} has numbers beyond 1e+-15 itself: its constants are not checked")
    return()
  endif()
  file(GLOB files "${dir}/*")
  foreach(f ${files})
    file(STRINGS "${f}" lines REGEX "${pattern}")
    list(LENGTH lines count)
    if(count GREATER 0)
      list(GET lines 0 first)
      get_filename_component(fname "${f}" NAME)
      string(SUBSTRING "${first}" 0 300 first)
      string(REPLACE ";" "," first "${first}")  # a list separator to CMake
      list(APPEND failures "${fname} (from ${robot}): ${count} lines with a constant beyond 1e+-15, the first: ${first}")
    endif()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# The provoking test arms: generated twice, compared, constants checked; name|file|options.
set(test_arms "awkward_arm|tests/data/urdf/awkward_arm.urdf|--formulation lagrange_euler --formulation improved_newton_euler")
foreach(arm ${test_arms})
  string(REPLACE "|" ";" fields "${arm}")
  list(GET fields 0 name)
  list(GET fields 1 file)
  list(GET fields 2 options)
  separate_arguments(options)
  foreach(run first second)
    execute_process(COMMAND "${DYNGEN}" generate "${file}" ${options} --out "${WORK}/${run}/test_${name}" --quiet
                    WORKING_DIRECTORY "${SOURCE}" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      list(APPEND failures "dyngen generate ${file} ${options} failed (${rc}): ${err}")
    endif()
  endforeach()
  file(GLOB produced RELATIVE "${WORK}/first/test_${name}" "${WORK}/first/test_${name}/*")
  foreach(f ${produced})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/first/test_${name}/${f}" "${WORK}/second/test_${name}/${f}"
                    RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      list(APPEND failures "${f}: two runs of the generator differ (non-determinism)")
    endif()
  endforeach()
  check_constants("${WORK}/first/test_${name}" "${file}" "${large_literal}")
endforeach()
foreach(robot ${robots})
  get_filename_component(name "${robot}" NAME_WE)
  # Two commands: generated/<name>/ holds the baked functions, generated/runtime/<name>/ the
  # runtime-parameter improved Newton-Euler and forward dynamics (README, "Generated code").
  foreach(run first second)
    file(MAKE_DIRECTORY "${WORK}/${run}/runtime")
    foreach(kind "" "runtime")
      set(options "")
      set(dir "${WORK}/${run}/${name}")
      if(kind STREQUAL "runtime")
        set(options --parameters runtime --formulation improved_newton_euler --extra forward_dynamics)
        set(dir "${WORK}/${run}/runtime/${name}")
      endif()
      execute_process(COMMAND "${DYNGEN}" generate "${robot}" ${options} --out "${dir}" --quiet
                      WORKING_DIRECTORY "${SOURCE}" RESULT_VARIABLE rc ERROR_VARIABLE err)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "dyngen generate ${robot} ${options} failed (${rc}): ${err}")
      endif()
    endforeach()
  endforeach()
  foreach(sub "${name}" "runtime/${name}")
    check_constants("${WORK}/first/${sub}" "${robot}" "${extreme_literal}")
    file(GLOB produced RELATIVE "${WORK}/first/${sub}" "${WORK}/first/${sub}/*")
    if(NOT IS_DIRECTORY "${SOURCE}/generated/${sub}")
      list(APPEND failures "generated/${sub}/ is missing: run scripts/regenerate.sh and commit it")
      continue()
    endif()
    file(GLOB committed RELATIVE "${SOURCE}/generated/${sub}" "${SOURCE}/generated/${sub}/*")
    if(NOT produced STREQUAL committed)
      list(APPEND failures "generated/${sub}/ holds [${committed}], the generator makes [${produced}]")
    endif()
    foreach(f ${produced})
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/first/${sub}/${f}" "${WORK}/second/${sub}/${f}"
                      RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        list(APPEND failures "${f}: two runs of the generator differ (non-determinism)")
      endif()
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/first/${sub}/${f}" "${SOURCE}/generated/${sub}/${f}"
                      RESULT_VARIABLE same)
      if(NOT same EQUAL 0)
        list(APPEND failures "generated/${sub}/${f} differs from what dyngen makes of ${robot}: run scripts/regenerate.sh and commit")
      endif()
    endforeach()
  endforeach()
endforeach()
foreach(parent "" "runtime/")
  file(GLOB generated_dirs RELATIVE "${SOURCE}/generated/${parent}" "${SOURCE}/generated/${parent}*")
  foreach(d ${generated_dirs})
    if(NOT (parent STREQUAL "" AND d STREQUAL "runtime") AND NOT EXISTS "${SOURCE}/robots/${d}.toml")
      list(APPEND failures "generated/${parent}${d}/ has no robots/${d}.toml")
    endif()
  endforeach()
endforeach()
if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "generated/ is stale:\n  ${text}")
endif()
message(STATUS "generated/ matches robots/ (${robots}), and two runs gave identical bytes")
