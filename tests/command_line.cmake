# The dyngen command line as a user meets it. Usage: cmake -DDYNGEN=... -DSOURCE=... -DWORK=... -P command_line.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failures "")

# run(<name> <expected: ok|fail> <stderr regex or ""> args...): runs dyngen in SOURCE.
macro(run name expect pattern)
  execute_process(COMMAND "${DYNGEN}" ${ARGN} WORKING_DIRECTORY "${SOURCE}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if("${expect}" STREQUAL "ok" AND NOT rc EQUAL 0)
    list(APPEND failures "${name}: exit ${rc}, expected 0: ${err}")
  elseif("${expect}" STREQUAL "fail" AND rc EQUAL 0)
    list(APPEND failures "${name}: exit 0, expected an error")
  endif()
  if(NOT "${pattern}" STREQUAL "" AND NOT "${err}" MATCHES "${pattern}")
    list(APPEND failures "${name}: stderr does not match '${pattern}': ${err}")
  endif()
endmacro()

set(state --q 0.1,0.2,0.3,0.4,0.5,0.6 --qd 0.7,-0.5,0.3,-0.2,0.9,-1.1 --qdd 1,-2,0.5,3,-1.5,2.5)

# The issue's acceptance line: five formulations, five identical rows.
run(eval_all ok "" eval robots/puma600.toml --formulation all ${state})
string(REGEX REPLACE "\n$" "" out "${out}")
string(REPLACE "\n" ";" rows "${out}")
list(LENGTH rows row_count)
if(NOT row_count EQUAL 5)
  list(APPEND failures "eval_all: ${row_count} rows, expected 5:\n${out}")
endif()
set(first_values "")
foreach(row ${rows})
  string(REGEX REPLACE "^[a-z_0-9]+ +" "" values "${row}")
  if(first_values STREQUAL "")
    set(first_values "${values}")
  elseif(NOT values STREQUAL first_values)
    list(APPEND failures "eval_all: rows differ:\n${out}")
  endif()
endforeach()

# One formulation prints the bare torques; both spellings of a negative vector work.
run(eval_one ok "" eval robots/stanford.toml --formulation newton_euler --q -1.2,0.8,0.5,1,1,1 --qd 0,0,0,0,0,0 --qdd 0,0,0,0,0,0)
set(spaced "${out}")
run(eval_equals ok "" eval robots/stanford.toml --formulation newton_euler --q=-1.2,0.8,0.5,1,1,1 --qd=0,0,0,0,0,0 --qdd=0,0,0,0,0,0)
if(NOT spaced STREQUAL out OR NOT out MATCHES "^[-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [-0-9.e]+ [-0-9.e]+\n$")
  list(APPEND failures "eval_one: '--q -v' and '--q=-v' differ or are not six numbers: '${spaced}' vs '${out}'")
endif()
run(eval_json ok "" eval robots/puma600.toml --json ${state})
if(NOT out MATCHES "^\\{\"robot\": \"puma600\", \"tau\": \\{\"lagrange_euler\": [[]")
  list(APPEND failures "eval_json: not the expected JSON: ${out}")
endif()

# Bad input: a clear message and a non-zero exit.
run(eval_short_vector fail "--q: 5 values given, the arm has 6 joints" eval robots/puma600.toml --q 1,2,3,4,5 --qd 0,0,0,0,0,0 --qdd 0,0,0,0,0,0)
run(eval_not_a_number fail "--qd: 'x' is not a finite number" eval robots/puma600.toml --q 1,2,3,4,5,6 --qd 0,x,0,0,0,0 --qdd 0,0,0,0,0,0)
run(eval_unknown_formulation fail "unknown formulation 'lagrange'" eval robots/puma600.toml --formulation lagrange ${state})
run(check_ok ok "links[[]3[]].inertia" check robots/puma600.toml)
if(NOT out MATCHES "puma600: 6 joints")
  list(APPEND failures "check_ok: no summary: ${out}")
endif()
run(check_strict fail "puma600.toml:[0-9]+: links[[]1[]].inertia: .*triangle" check --strict robots/puma600.toml)
run(check_bad_file fail "negative_mass.toml:[0-9]+: links[[]2[]].mass" check tests/data/bad/negative_mass.toml)
run(check_missing_file fail "no_such.toml" check robots/no_such.toml)

# generate: errors leave nothing behind.
run(generate_missing_parent fail "does not exist" generate robots/puma600.toml --out "${WORK}/no/such/dir" --quiet)
if(EXISTS "${WORK}/no")
  list(APPEND failures "generate_missing_parent: created ${WORK}/no")
endif()
run(generate_bad_robot fail "negative_mass.toml:[0-9]+" generate tests/data/bad/negative_mass.toml --out "${WORK}/bad" --quiet)
if(EXISTS "${WORK}/bad")
  list(APPEND failures "generate_bad_robot: wrote ${WORK}/bad")
endif()
run(generate_one ok "" generate robots/puma600.toml --out "${WORK}/ine" --formulation improved_newton_euler --scalar float --quiet)
file(GLOB written RELATIVE "${WORK}/ine" "${WORK}/ine/*")
if(NOT written STREQUAL "puma600_dynamics.h;puma600_improved_newton_euler.cpp")
  list(APPEND failures "generate_one: wrote [${written}]")
endif()
run(generate_progress ok "expand.*simplify.*emit.*puma600_improved_newton_euler_tau" generate robots/puma600.toml --out "${WORK}/all")

# Every simplification switch and the float-only output still give firmware-clean code.
foreach(flags "--no-fold" "--no-trig" "--no-cse" "--no-factor" "--no-group" "--scalar;float")
  string(REPLACE ";" "_" tag "${flags}")
  run(generate${tag} ok "" generate tests/data/arms/prismatic_first.toml --out "${WORK}/flags${tag}" --quiet ${flags})
  file(GLOB sources "${WORK}/flags${tag}/*.cpp")
  foreach(src ${sources})
    execute_process(COMMAND "${CXX}" -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti
                            -c "${src}" -o "${src}.o" -I "${WORK}/flags${tag}"
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      list(APPEND failures "generate ${flags}: ${src} does not compile: ${err}")
    endif()
  endforeach()
endforeach()

# A repeated formulation is a usage error; regenerating fewer formulations removes the others.
run(generate_twice fail "given twice" generate robots/puma600.toml --out "${WORK}/twice" --formulation improved_newton_euler
    --formulation newton_euler --formulation newton_euler --quiet)
run(generate_fewer ok "" generate robots/puma600.toml --out "${WORK}/all" --formulation newton_euler --quiet)
file(GLOB left RELATIVE "${WORK}/all" "${WORK}/all/*")
if(NOT left STREQUAL "puma600_dynamics.h;puma600_newton_euler.cpp")
  list(APPEND failures "generate_fewer: ${WORK}/all holds [${left}]")
endif()

# simulate: CSV with a header and one row per sample, an SVG beside it; bad values are usage errors.
file(MAKE_DIRECTORY "${WORK}/sim")
run(simulate ok "" simulate robots/puma560.toml --duration 0.2 --dt 0.001 --every 20 --q0 0,0.5,0.3,0,0.2,0
    --tau 0 --out "${WORK}/sim/run.csv")
file(STRINGS "${WORK}/sim/run.csv" csv_rows)
list(LENGTH csv_rows csv_count)
list(GET csv_rows 0 csv_header)
if(NOT csv_count EQUAL 12 OR NOT csv_header STREQUAL "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,energy")
  list(APPEND failures "simulate: ${csv_count} rows, header '${csv_header}'")
endif()
if(NOT EXISTS "${WORK}/sim/run.svg" OR EXISTS "${WORK}/sim/run.csv.tmp")
  list(APPEND failures "simulate: no run.svg beside run.csv, or a temporary left behind")
endif()
run(simulate_bad_dt fail "--dt: must be positive" simulate robots/puma600.toml --dt 0 --out "${WORK}/sim/x.csv")
run(simulate_short_q0 fail "--q0: 5 values given, the arm has 6 joints" simulate robots/puma600.toml --q0 1,2,3,4,5
    --out "${WORK}/sim/x.csv")
run(simulate_steps fail "not a whole number of steps" simulate robots/puma600.toml --duration 0.0015 --dt 0.001
    --out "${WORK}/sim/x.csv")
if(EXISTS "${WORK}/sim/x.csv")
  list(APPEND failures "simulate: a failed run wrote x.csv")
endif()

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "command line:\n  ${text}")
endif()
message(STATUS "command line: all checks passed")
