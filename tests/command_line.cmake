# The dyngen command line as a user meets it.
# Usage: cmake -DDYNGEN=... -DSOURCE=... -DWORK=... -DVERSION=<project version> -DGINAC_VERSION=<pkg-config's>
#              [-DCOMPILE_SWITCHES=OFF: do not compile the output of every switch] -P command_line.cmake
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

# --version: CMakeLists.txt's project version and the GiNaC that generated/ depends on.
run(version ok "" --version)
if(NOT out STREQUAL "dyngen ${VERSION}\nGiNaC ${GINAC_VERSION}\n")
  list(APPEND failures "version: printed '${out}', expected 'dyngen ${VERSION}', 'GiNaC ${GINAC_VERSION}'")
endif()

# --out: created with its missing parents; by default generated/<name> under the working directory.
set(cheap --formulation improved_newton_euler --extra none --quiet)
run(generate_missing_parent ok "" generate robots/puma600.toml --out "${WORK}/no/such/dir" ${cheap})
if(NOT EXISTS "${WORK}/no/such/dir/puma600_dynamics.h" OR NOT EXISTS "${WORK}/no/such/dir/puma600_improved_newton_euler.cpp")
  list(APPEND failures "generate_missing_parent: no files in ${WORK}/no/such/dir")
endif()
file(MAKE_DIRECTORY "${WORK}/elsewhere")
execute_process(COMMAND "${DYNGEN}" generate "${SOURCE}/robots/puma600.toml" ${cheap} WORKING_DIRECTORY "${WORK}/elsewhere"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/elsewhere/generated/puma600/puma600_dynamics.h")
  list(APPEND failures "generate_default_out: exit ${rc}, no generated/puma600 under the working directory: ${err}")
endif()
# generate: errors leave nothing behind.
file(WRITE "${WORK}/plain_file" "not a directory\n")
run(generate_under_file fail "plain_file/sub/dir: cannot create the output directory: .*plain_file is not a directory"
    generate robots/puma600.toml --out "${WORK}/plain_file/sub/dir" ${cheap})
file(READ "${WORK}/plain_file" plain)
if(IS_DIRECTORY "${WORK}/plain_file" OR NOT plain STREQUAL "not a directory\n")
  list(APPEND failures "generate_under_file: ${WORK}/plain_file changed")
endif()
run(generate_bad_robot fail "negative_mass.toml:[0-9]+" generate tests/data/bad/negative_mass.toml --out "${WORK}/bad" --quiet)
if(EXISTS "${WORK}/bad")
  list(APPEND failures "generate_bad_robot: wrote ${WORK}/bad")
endif()
run(generate_one ok "" generate tests/data/arms/prismatic_first.toml --out "${WORK}/ine" --formulation improved_newton_euler --scalar float --quiet)
file(GLOB written RELATIVE "${WORK}/ine" "${WORK}/ine/*")
if(NOT written STREQUAL "prismatic_first_bias.cpp;prismatic_first_derivatives.cpp;prismatic_first_dynamics.h;prismatic_first_forward_dynamics.cpp;prismatic_first_improved_newton_euler.cpp;prismatic_first_inertia.cpp;prismatic_first_regressor.cpp")
  list(APPEND failures "generate_one: wrote [${written}]")
endif()
run(generate_no_extra ok "" generate robots/puma600.toml --out "${WORK}/bare" --formulation improved_newton_euler --extra none --quiet)
file(GLOB written RELATIVE "${WORK}/bare" "${WORK}/bare/*")
if(NOT written STREQUAL "puma600_dynamics.h;puma600_improved_newton_euler.cpp")
  list(APPEND failures "generate_no_extra: wrote [${written}]")
endif()
run(generate_bad_extra fail "--extra: unknown 'jacobian'" generate robots/puma600.toml --out "${WORK}/bad" --extra jacobian)
run(generate_none_and_more fail "--extra: 'none' cannot be combined" generate robots/puma600.toml --out "${WORK}/bad"
    --extra none --extra regressor)
run(generate_none_twice fail "--extra: 'none' given twice" generate robots/puma600.toml --out "${WORK}/bad"
    --extra none --extra none)
run(generate_bad_parameters fail "--parameters" generate robots/puma600.toml --out "${WORK}/bad" --parameters soft)
if(EXISTS "${WORK}/bad")
  list(APPEND failures "generate_bad_extra/parameters: wrote ${WORK}/bad")
endif()
run(generate_list_runtime ok "" generate robots/puma600.toml --parameters runtime --formulation improved_newton_euler --list-outputs)
if(NOT out STREQUAL "puma600_dynamics_p.h\npuma600_improved_newton_euler_p.cpp\npuma600_inertia_p.cpp\npuma600_bias_p.cpp\npuma600_forward_dynamics_p.cpp\npuma600_derivatives_p.cpp\n")
  list(APPEND failures "generate_list_runtime: '${out}'")
endif()
run(generate_progress ok "expand.*simplify.*emit.*prismatic_first_improved_newton_euler_tau" generate tests/data/arms/prismatic_first.toml --out "${WORK}/all")

# Every simplification switch and the float-only output still give firmware-clean code.
foreach(flags "--no-fold" "--no-trig" "--no-cse" "--no-factor" "--no-group" "--scalar;float" "--parameters;runtime"
              "--parameters;runtime;--no-fold" "--trig;libm" "--trig;builtin" "--trig;builtin;--scalar;float")
  string(REPLACE ";" "_" tag "${flags}")
  run(generate${tag} ok "" generate tests/data/arms/prismatic_first.toml --out "${WORK}/flags${tag}" --quiet ${flags})
  if(DEFINED COMPILE_SWITCHES AND NOT COMPILE_SWITCHES)  # the sanitizer build: generated, compiled by the plain build's run
    continue()
  endif()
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

# --no-fold on an arm with exact kinematics: the exact base parameters come from the unfolded
# program too (its constants k1, k2, ... at their values), and K is the folded one, the committed.
run(generate_no_fold_exact_k ok "" generate robots/puma600.toml --out "${WORK}/nofold_puma" --no-fold
    --formulation improved_newton_euler --extra regressor --quiet)
set(unfolded "")
if(EXISTS "${WORK}/nofold_puma/puma600_regressor.cpp")
  file(STRINGS "${WORK}/nofold_puma/puma600_regressor.cpp" unfolded REGEX "^  piB\\[")
endif()
list(LENGTH unfolded unfolded_count)
file(STRINGS "${SOURCE}/generated/puma600/puma600_regressor.cpp" folded REGEX "^  piB\\[")
if(unfolded_count EQUAL 0 OR NOT "${unfolded}" STREQUAL "${folded}")
  list(APPEND failures "generate --no-fold: the base parameters differ from the committed ones")
endif()

# --trig takes libm or builtin only; whichever is given is in the regenerate line.
run(generate_bad_trig fail "trig" generate robots/puma600.toml --out "${WORK}/badtrig" --trig fast --quiet)
file(READ "${WORK}/flags--trig_libm/prismatic_first_improved_newton_euler.cpp" text)
if(NOT text MATCHES "regenerate   dyngen generate tests/data/arms/prismatic_first.toml --trig libm\n")
  list(APPEND failures "--trig libm: not in the regenerate line")
endif()

# A repeated formulation is a usage error; regenerating fewer formulations removes the others.
run(generate_twice fail "given twice" generate robots/puma600.toml --out "${WORK}/twice" --formulation improved_newton_euler
    --formulation newton_euler --formulation newton_euler --quiet)
run(generate_fewer ok "" generate tests/data/arms/prismatic_first.toml --out "${WORK}/all" --formulation newton_euler --quiet)
file(GLOB left RELATIVE "${WORK}/all" "${WORK}/all/*")
if(NOT left STREQUAL "prismatic_first_bias.cpp;prismatic_first_derivatives.cpp;prismatic_first_dynamics.h;prismatic_first_forward_dynamics.cpp;prismatic_first_inertia.cpp;prismatic_first_newton_euler.cpp;prismatic_first_regressor.cpp")
  list(APPEND failures "generate_fewer: ${WORK}/all holds [${left}]")
endif()
# Runtime-parameter files live beside the baked ones; each kind removes only its own.
run(generate_runtime ok "" generate tests/data/arms/prismatic_first.toml --out "${WORK}/all" --parameters runtime
    --formulation improved_newton_euler --extra forward_dynamics --quiet)
file(GLOB left RELATIVE "${WORK}/all" "${WORK}/all/*")
if(NOT left STREQUAL "prismatic_first_bias.cpp;prismatic_first_derivatives.cpp;prismatic_first_dynamics.h;prismatic_first_dynamics_p.h;prismatic_first_forward_dynamics.cpp;prismatic_first_forward_dynamics_p.cpp;prismatic_first_improved_newton_euler_p.cpp;prismatic_first_inertia.cpp;prismatic_first_newton_euler.cpp;prismatic_first_regressor.cpp")
  list(APPEND failures "generate_runtime: ${WORK}/all holds [${left}]")
endif()

# base-parameters: the set, and least squares from samples. The samples are torques that
# dyngen eval computes at 30 states (some joints at rest, for Coulomb friction), so the robot
# file's own base parameters must come back.
run(base_parameters ok "" base-parameters robots/puma600.toml)
if(NOT out MATCHES "puma600: 58 base parameters of 84" OR NOT out MATCHES "no effect on the torques \\(9\\): m1 ")
  list(APPEND failures "base_parameters: ${out}")
endif()
set(csv "# q1..q6, qd1..qd6, qdd1..qdd6, tau1..tau6\n")
foreach(k RANGE 1 30)
  set(q "")
  set(qd "")
  set(qdd "")
  foreach(i RANGE 1 6)
    math(EXPR a "(${k} * 37 + ${i} * 53) % 629 - 314")
    math(EXPR b "(${k} * 71 + ${i} * 29) % 401 - 200")
    math(EXPR c "(${k} * 13 + ${i} * 97) % 1001 - 500")
    math(EXPR rest "(${k} + ${i}) % 4")
    if(rest EQUAL 0)
      set(b 0)
    endif()
    string(APPEND q ",${a}e-2")
    string(APPEND qd ",${b}e-2")
    string(APPEND qdd ",${c}e-2")
  endforeach()
  string(SUBSTRING "${q}" 1 -1 q)
  string(SUBSTRING "${qd}" 1 -1 qd)
  string(SUBSTRING "${qdd}" 1 -1 qdd)
  run(eval_sample ok "" eval robots/puma600.toml --formulation improved_newton_euler --q=${q} --qd=${qd} --qdd=${qdd})
  string(REPLACE " " "," tau "${out}")
  string(APPEND csv "${q},${qd},${qdd},${tau}")
endforeach()
file(WRITE "${WORK}/samples.csv" "${csv}")
run(identify ok "" base-parameters robots/puma600.toml --data "${WORK}/samples.csv")
string(REGEX MATCHALL "\n +[0-9]+ +[-0-9.e+]+ +[-0-9.e+]+  " rows "${out}")
list(LENGTH rows identified)
if(NOT out MATCHES "identified from 30 samples \\(180 equations\\)" OR NOT identified EQUAL 58)
  list(APPEND failures "identify: ${identified} rows: ${out}")
endif()
# Exact torques: the robot file's own base parameters come back, to rounding.
if(NOT out MATCHES "largest [|]identified - robot file[|] ([0-9.]+e-(0[89]|1[0-9])|0) ")
  list(APPEND failures "identify: the robot file's base parameters did not come back: ${out}")
endif()
# The same samples with a header and spaces after the commas; the same rows again and again
# excite nothing new, which is an error, not an answer.
file(READ "${WORK}/samples.csv" plain)
string(REPLACE "," ", " spaced "${plain}")
file(WRITE "${WORK}/spaced.csv" "q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6,tau1,tau2,tau3,tau4,tau5,tau6\n${spaced}")
run(identify_spaced ok "" base-parameters robots/puma600.toml --data "${WORK}/spaced.csv")
if(NOT out MATCHES "identified from 30 samples")
  list(APPEND failures "identify_spaced: ${out}")
endif()
string(REGEX MATCH "\n[^#][^\n]*\n" one_row "${plain}")
string(REPEAT "${one_row}" 20 same_rows)
file(WRITE "${WORK}/same.csv" "${same_rows}")
run(identify_not_exciting fail "do not excite every base parameter" base-parameters robots/puma600.toml --data "${WORK}/same.csv")
if(NOT out STREQUAL "")
  list(APPEND failures "identify_not_exciting: printed a result: ${out}")
endif()
file(WRITE "${WORK}/nan.csv" "nan${one_row}")
run(identify_nan_first fail "nan.csv:1: 'nan" base-parameters robots/puma600.toml --data "${WORK}/nan.csv")

# An arm whose D(q) is singular (a last link with nothing to move): the torques are generated,
# forward dynamics is left out with a warning, and asking for it by name is an error.
file(WRITE "${WORK}/massless.toml" "name = \"massless\"\nconvention = \"standard\"\ngravity = [0.0, 0.0, -9.80665]\n"
  "[[links]]\njoint = \"revolute\"\nalpha = 90.0\na = 0.3\nd = 0.0\ntheta = 0.0\nmass = 1.2\ncom = [0.15, 0.02, 0.0]\n"
  "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]\nviscous = 0.0\n"
  "[[links]]\njoint = \"revolute\"\nalpha = 0.0\na = 0.1\nd = 0.0\ntheta = 0.0\nmass = 0.0\ncom = [0.0, 0.0, 0.0]\n"
  "inertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\nviscous = 0.0\n")
run(generate_singular ok "no D.-1, forward dynamics or its derivatives generated: D[(]q[)] is singular at joint 2"
    generate "${WORK}/massless.toml"
    --out "${WORK}/massless" --quiet)
run(generate_singular_listed ok "" generate "${WORK}/massless.toml" --list-outputs)
file(GLOB written RELATIVE "${WORK}/massless" "${WORK}/massless/*")
string(REPLACE "\n" ";" listed "${out}")
list(REMOVE_ITEM listed "")
list(SORT listed)
if(NOT written STREQUAL listed OR written MATCHES "forward_dynamics")
  list(APPEND failures "generate_singular: wrote [${written}], lists [${listed}]")
endif()
run(generate_singular_asked fail "massless.toml: no forward dynamics: D[(]q[)] is singular" generate "${WORK}/massless.toml"
    --out "${WORK}/massless2" --extra forward_dynamics --quiet)
# An arm whose D(q) is singular only where two axes line up (the PUMA-600 with massless links 4
# and 5: at q5 = 0 joints 4 and 6 turn link 6 alike): everything is generated, and the functions
# that factorize D return the index of the pivot that vanishes there, 6, and 0 elsewhere.
run(generate_wrist_singular ok "" generate tests/data/singular/puma600_massless_wrist.toml --out "${WORK}/wrist"
    --formulation improved_newton_euler --extra inertia --extra forward_dynamics --extra derivatives --quiet)
file(WRITE "${WORK}/wrist/main.cpp" "#include <cstdio>\n#include \"puma600_massless_wrist_dynamics.h\"\n"
  "int main() {\n  double q[6] = {0.1, 0.2, 0.3, 0.4, 0.0, 0.6}, qd[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6}, tau[6] = {1, 2, 3, 4, 5, 6};\n"
  "  double qdd[6], a[36], b[36], c[36];\n  float qf[6], qdf[6], tauf[6], qddf[6], af[36], bf[36], cf[36];\n"
  "  for (int i = 0; i < 6; ++i) qf[i] = (float)q[i], qdf[i] = (float)qd[i], tauf[i] = (float)tau[i];\n"
  "  const int s0 = puma600_massless_wrist_forward_dynamics(q, qd, tau, qdd);\n"
  "  const int s1 = puma600_massless_wrist_forward_dynamics_derivatives(q, qd, tau, a, b, c);\n"
  "  const int s2 = puma600_massless_wrist_forward_dynamics_f(qf, qdf, tauf, qddf);\n"
  "  const int s3 = puma600_massless_wrist_forward_dynamics_derivatives_f(qf, qdf, tauf, af, bf, cf);\n"
  "  q[4] = 0.7;\n  const int s4 = puma600_massless_wrist_forward_dynamics(q, qd, tau, qdd);\n"
  "  const int s5 = puma600_massless_wrist_forward_dynamics_derivatives(q, qd, tau, a, b, c);\n"
  "  std::printf(\"%d %d %d %d %d %d\\n\", s0, s1, s2, s3, s4, s5);\n  return 0;\n}\n")
file(GLOB wrist_sources "${WORK}/wrist/*.cpp")
execute_process(COMMAND "${CXX}" -std=c++17 -O1 -Wall -Wextra -Werror ${wrist_sources} -I "${WORK}/wrist" -o "${WORK}/wrist/run"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  list(APPEND failures "wrist: does not compile: ${err}")
else()
  execute_process(COMMAND "${WORK}/wrist/run" RESULT_VARIABLE rc OUTPUT_VARIABLE statuses)
  if(NOT statuses STREQUAL "6 6 6 6 0 0\n")
    list(APPEND failures "wrist: the pivot statuses at q5 = 0 (double, float) and at q5 = 0.7 are '${statuses}', not '6 6 6 6 0 0'")
  endif()
endif()
# --forward-dynamics aba: the articulated-body algorithm's code, which the PUMA-600 does not pick
# by itself (it costs more there), emitted, compiled and checked: it inverts the generated torques,
# and on the massless wrist it reports a wrist pivot at q5 = 0 and none at q5 = 0.7.
run(generate_aba ok "" generate robots/puma600.toml --out "${WORK}/aba" --formulation improved_newton_euler
    --extra forward_dynamics --forward-dynamics aba --quiet)
file(READ "${WORK}/aba/puma600_dynamics.h" aba_header)
if(NOT aba_header MATCHES "articulated-body algorithm")
  list(APPEND failures "generate --forward-dynamics aba: the header does not say the articulated-body algorithm")
endif()
run(generate_aba_wrist ok "" generate tests/data/singular/puma600_massless_wrist.toml --out "${WORK}/aba_wrist"
    --formulation improved_newton_euler --extra forward_dynamics --forward-dynamics aba --quiet)
file(READ "${WORK}/aba_wrist/puma600_massless_wrist_dynamics.h" aba_header)
if(NOT aba_header MATCHES "articulated-body algorithm")
  list(APPEND failures "generate --forward-dynamics aba (wrist): the header does not say the articulated-body algorithm")
endif()
file(WRITE "${WORK}/aba/main.cpp" "#include <cmath>\n#include <cstdio>\n#include \"puma600_dynamics.h\"\n"
  "int main() {\n  double worst = 0, worst_f = 0;\n  int status = 0;\n"
  "  for (int k = 0; k < 100; ++k) {\n    double q[6], qd[6], qdd[6], tau[6], out[6];\n    float qf[6], qdf[6], tauf[6], outf[6];\n"
  "    for (int i = 0; i < 6; ++i) q[i] = std::sin(1.3 * k + i), qd[i] = 2 * std::cos(0.7 * k + 2 * i), qdd[i] = 5 * std::sin(0.3 * k - i);\n"
  "    puma600_improved_newton_euler_tau(q, qd, qdd, tau);\n    status |= puma600_forward_dynamics(q, qd, tau, out);\n"
  "    for (int i = 0; i < 6; ++i) qf[i] = (float)q[i], qdf[i] = (float)qd[i], tauf[i] = (float)tau[i];\n"
  "    status |= puma600_forward_dynamics_f(qf, qdf, tauf, outf);\n"
  "    for (int i = 0; i < 6; ++i) {\n      worst = std::fmax(worst, std::fabs(out[i] - qdd[i]) / 5);\n"
  "      worst_f = std::fmax(worst_f, std::fabs(outf[i] - qdd[i]) / 5);\n    }\n  }\n"
  "  std::printf(\"%d %d %d\\n\", status, worst < 1e-9, worst_f < 1e-2);\n  return 0;\n}\n")
file(WRITE "${WORK}/aba_wrist/main.cpp" "#include <cstdio>\n#include \"puma600_massless_wrist_dynamics.h\"\n"
  "int main() {\n  double q[6] = {0.1, 0.2, 0.3, 0.4, 0.0, 0.6}, qd[6] = {0.1, -0.2, 0.3, 0.4, -0.5, 0.6}, tau[6] = {1, 2, 3, 4, 5, 6}, qdd[6];\n"
  "  const int s0 = puma600_massless_wrist_forward_dynamics(q, qd, tau, qdd);\n"
  "  q[4] = 0.7;\n  const int s1 = puma600_massless_wrist_forward_dynamics(q, qd, tau, qdd);\n"
  "  std::printf(\"%d %d\\n\", s0 >= 4 && s0 <= 6, s1);\n  return 0;\n}\n")
foreach(case aba aba_wrist)
  file(GLOB case_sources "${WORK}/${case}/*.cpp")
  execute_process(COMMAND "${CXX}" -std=c++17 -O1 -Wall -Wextra -Wpedantic -Werror ${case_sources} -I "${WORK}/${case}"
                  -o "${WORK}/${case}/run" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(APPEND failures "${case}: does not compile: ${err}")
    continue()
  endif()
  execute_process(COMMAND "${WORK}/${case}/run" RESULT_VARIABLE rc OUTPUT_VARIABLE printed)
  set(expected "0 1 1\n")
  if(case STREQUAL "aba_wrist")
    set(expected "1 0\n")
  endif()
  if(NOT printed STREQUAL expected)
    list(APPEND failures "${case}: printed '${printed}', expected '${expected}' (statuses, then whether FD(tau(qdd)) = qdd in double and float)")
  endif()
endforeach()
run(generate_singular_inertia_asked fail "massless.toml: no D.-1 [(]--extra inertia[)]: D[(]q[)] is singular" generate
    "${WORK}/massless.toml" --out "${WORK}/massless3" --extra inertia --quiet)
run(generate_singular_bias_asked ok "" generate "${WORK}/massless.toml" --out "${WORK}/massless4" --extra bias --quiet)
run(generate_runtime_regressor fail "the regressor has no parameters" generate robots/puma600.toml --out "${WORK}/bad"
    --parameters runtime --extra regressor --quiet)

file(WRITE "${WORK}/short.csv" "q\n1,2,3,4,5\n")
run(identify_short_row fail "short.csv:2: 5 values, expected 24" base-parameters robots/puma600.toml --data "${WORK}/short.csv")
file(WRITE "${WORK}/few.csv" "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n")
run(identify_too_few fail "fewer than the 58 base parameters" base-parameters robots/puma600.toml --data "${WORK}/few.csv")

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
