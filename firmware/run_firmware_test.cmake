# Builds every float function of the PUMA-600 for a Cortex-M4F, runs them under QEMU
# (mps2-an386, with semihosting, -icount shift=0), and compares what they print with the host's
# double results; reports each function's .text size, op counts, largest error and
# instructions per call (when DYNGEN is given: with libm trigonometry, the arm generated with
# --trig libm, and with --trig builtin, the default; without it: GENERATED's as it is).
#
#   cmake [-DARM_GXX=<arm-none-eabi-g++>] [-DQEMU=<qemu-system-arm>] [-DHOST_CXX=<c++>]
#         [-DGENERATED=<dir with puma600_*.cpp>] [-DRUNTIME_GENERATED=<dir with puma600_*_p.cpp>]
#         [-DDYNGEN=<dyngen executable>] [-DWORK=<scratch dir>] [-DTOLERANCE_SCALE=1]
#         [-DQEMU_TIMEOUT=<s>] -P firmware/run_firmware_test.cmake
# GENERATED defaults to the committed generated/puma600, RUNTIME_GENERATED to GENERATED when
# that holds puma600_dynamics_p.h (the build tree's does), else to ../runtime/puma600 beside it
# (the committed generated/runtime/puma600), WORK to ./build-firmware. With DYNGEN, GENERATED
# and RUNTIME_GENERATED feed the host reference only, and the image is built from what DYNGEN
# generates (below); without it, the image is built from them and the --trig builtin columns say
# "–". The robot file is robots/puma600.toml either way: GENERATED must be made from it.
#
# Without the cross compiler or QEMU it prints "dyngen firmware test SKIPPED: ..." and succeeds,
# which ctest reports as skipped (SKIP_REGULAR_EXPRESSION); with DYNGEN_REQUIRE_FIRMWARE=1 in
# the environment that is an error instead. WORK is kept between runs, so that a second run
# recompiles nothing.
cmake_minimum_required(VERSION 3.25)
get_filename_component(FIRMWARE_DIR "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
if(NOT GENERATED)
  set(GENERATED "${FIRMWARE_DIR}/../generated/puma600")
endif()
get_filename_component(GENERATED "${GENERATED}" ABSOLUTE)
if(NOT WORK)
  set(WORK "${CMAKE_CURRENT_BINARY_DIR}/build-firmware")  # run from the repository root: build*/ is ignored
endif()
if(NOT RUNTIME_GENERATED)
  if(EXISTS "${GENERATED}/puma600_dynamics_p.h")
    set(RUNTIME_GENERATED "${GENERATED}")
  else()
    set(RUNTIME_GENERATED "${GENERATED}/../runtime/puma600")
  endif()
endif()
get_filename_component(RUNTIME_GENERATED "${RUNTIME_GENERATED}" ABSOLUTE)
if(NOT TOLERANCE_SCALE)
  set(TOLERANCE_SCALE 1)  # multiplies compare.cpp's per-row tolerances
endif()
if(NOT QEMU_TIMEOUT)
  set(QEMU_TIMEOUT 60)  # the run itself takes well under a second
endif()

# ---- the tools; absent ones skip the test ----
if(NOT ARM_GXX)
  find_program(ARM_GXX arm-none-eabi-g++)
endif()
if(NOT QEMU)
  find_program(QEMU qemu-system-arm)
endif()
set(missing "")
if(NOT ARM_GXX OR NOT EXISTS "${ARM_GXX}")
  list(APPEND missing "arm-none-eabi-g++ (Debian: gcc-arm-none-eabi)")
endif()
if(NOT QEMU OR NOT EXISTS "${QEMU}")
  list(APPEND missing "qemu-system-arm (Debian: qemu-system-arm)")
endif()
if(missing)
  list(JOIN missing ", " text)
  if("$ENV{DYNGEN_REQUIRE_FIRMWARE}")
    message(FATAL_ERROR "dyngen firmware test: DYNGEN_REQUIRE_FIRMWARE is set, but not found: ${text}")
  endif()
  message("dyngen firmware test SKIPPED: not found: ${text}")
  return()
endif()
# The rest of the cross tools sit beside the compiler: /usr/bin/arm-none-eabi-{gcc,nm,objdump,size}.
string(REGEX REPLACE "g\\+\\+$" "" ARM_PREFIX "${ARM_GXX}")
foreach(tool gcc nm objdump size)
  if(NOT EXISTS "${ARM_PREFIX}${tool}")
    message(FATAL_ERROR "dyngen firmware test: ${ARM_GXX} is there, ${ARM_PREFIX}${tool} is not")
  endif()
endforeach()
# The compiler without its C library is a broken installation, not a reason to skip.
execute_process(COMMAND "${ARM_GXX}" -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
                        -print-file-name=librdimon.a OUTPUT_VARIABLE rdimon OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT IS_ABSOLUTE "${rdimon}")
  message(FATAL_ERROR "dyngen firmware test: ${ARM_GXX} has no newlib (librdimon.a); "
                      "install libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib")
endif()
foreach(f ${GENERATED}/puma600_dynamics.h ${GENERATED}/puma600_lagrange_euler.cpp ${RUNTIME_GENERATED}/puma600_dynamics_p.h)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "dyngen firmware test: ${f} does not exist")
  endif()
endforeach()

# The flags are the project's; none may come from the environment (a host -march=native would
# break the cross build, and either would change what is measured).
foreach(var CFLAGS CXXFLAGS CPPFLAGS LDFLAGS)
  unset(ENV{${var}})
endforeach()

string(TIMESTAMP t0 "%s")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dyngen firmware test: ${what} failed (${rc}):\n${out}")
  endif()
endfunction()
# Every core: the ARM build is one long file (Lagrange-Euler, first in the list) beside many
# short ones, so two jobs take about as long as that file alone.
cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)

# ---- the arm generated again by DYNGEN, into dir, as name, with the given dyngen options.
# Regenerated when dyngen or the robot file changes (a stamp of both and of the options); dyngen's
# output is deterministic, so a regeneration that changes nothing recompiles nothing
# (copy_if_different).
function(generate_copy dir name)
  file(READ "${FIRMWARE_DIR}/../robots/puma600.toml" toml)
  string(REPLACE "name = \"puma600\"" "name = \"${name}\"" renamed "${toml}")
  file(SHA256 "${DYNGEN}" dyngen_hash)
  string(SHA256 stamp "${dyngen_hash}${renamed}${ARGN}")
  set(stamp_file "${dir}/stamp")
  set(old_stamp "")
  if(EXISTS "${stamp_file}")
    file(READ "${stamp_file}" old_stamp)
  endif()
  set(complete OFF)  # the stamp matches and every file the last generation made is still there
  if(old_stamp STREQUAL stamp AND EXISTS "${dir}/made")
    file(STRINGS "${dir}/made" made_before)
    set(complete ON)
    foreach(file_name ${made_before})
      if(NOT EXISTS "${dir}/${file_name}")
        set(complete OFF)
      endif()
    endforeach()
  endif()
  if(complete)
    return()
  endif()
  file(REMOVE_RECURSE "${dir}/new")
  file(MAKE_DIRECTORY "${dir}/new")
  file(WRITE "${dir}/${name}.toml" "${renamed}")
  # Each group must be of another kind (baked, --parameters runtime): dyngen prunes the other
  # functions of its kind from --out, so two groups of one kind would leave only the last's.
  set(options "${ARGN}")
  while(options)  # one dyngen run per group of options, the groups separated by --then
    list(FIND options "--then" at)
    if(at EQUAL -1)
      set(group ${options})
      set(options "")
    else()
      list(SUBLIST options 0 ${at} group)
      if(at EQUAL 0)
        message(FATAL_ERROR "dyngen firmware test: generate_copy(${name}): an empty group of options before --then")
      endif()
      math(EXPR next "${at} + 1")
      list(SUBLIST options ${next} -1 options)
    endif()
    run("dyngen generate ${group}" "${DYNGEN}" generate "${dir}/${name}.toml" ${group} --out "${dir}/new" --quiet)
  endwhile()
  file(GLOB made "${dir}/new/*")
  set(made_names "")
  foreach(f ${made})
    get_filename_component(file_name "${f}" NAME)
    file(COPY_FILE "${f}" "${dir}/${file_name}" ONLY_IF_DIFFERENT)
    string(APPEND made_names "${file_name}\n")
  endforeach()
  file(REMOVE_RECURSE "${dir}/new")
  file(WRITE "${dir}/made" "${made_names}")
  file(WRITE "${stamp_file}" "${stamp}")
endfunction()

# The image's main build has libm trigonometry: since dyngen's default became builtin in float
# too (generator/emit.hpp), that is the whole arm generated again with --trig libm (its float
# functions are what the default generated before; the host reference keeps GENERATED, whose
# double code they are compared with). Then the arm once more as the default makes it
# (--trig builtin), float only, renamed puma600_builtin so that both link into one image: main
# runs and counts what computes trigonometry of it (the improved N-E and the family), and every
# one of its objects is checked below for software double, so that the default output of every
# function but Lagrange-Euler's is cross-compiled and checked. Without DYNGEN the image is built from GENERATED as it
# is, and the builtin build is left out.
set(arm_generated "${GENERATED}")
set(arm_runtime "${RUNTIME_GENERATED}")
set(builtin_dir "")
if(DYNGEN)
  set(arm_generated "${WORK}/libm")
  set(arm_runtime "${WORK}/libm")
  generate_copy("${arm_generated}" puma600 --trig libm --then --trig libm --parameters runtime
                --formulation improved_newton_euler --extra forward_dynamics)
  set(builtin_dir "${WORK}/builtin")
  # Lagrange-Euler left out: its float body is its libm twin's, checked above, beside the kernel
  # that every other object here has, and its ARM compile is the longest of the test.
  generate_copy("${builtin_dir}" puma600_builtin --trig builtin --scalar float --formulation recursive_lagrange
                --formulation recursive_lagrange_3x3 --formulation newton_euler --formulation improved_newton_euler
                --then --trig builtin --scalar float --parameters runtime --formulation improved_newton_euler
                --extra forward_dynamics)
endif()

# ---- host: the double reference and the comparison ----
set(host_options "")
if(HOST_CXX)
  list(APPEND host_options "-DCMAKE_CXX_COMPILER=${HOST_CXX}")
endif()
run("configuring the host build" "${CMAKE_COMMAND}" -S "${FIRMWARE_DIR}" -B "${WORK}/host"
    "-DDYNGEN_GENERATED_DIR=${GENERATED}" "-DDYNGEN_RUNTIME_DIR=${RUNTIME_GENERATED}" ${host_options})
run("building the host reference" "${CMAKE_COMMAND}" --build "${WORK}/host" --parallel ${jobs})
string(TIMESTAMP t1 "%s")

# ---- the Cortex-M4F image ----
run("configuring the firmware build" "${CMAKE_COMMAND}" -S "${FIRMWARE_DIR}" -B "${WORK}/arm"
    "-DCMAKE_TOOLCHAIN_FILE=${FIRMWARE_DIR}/cortex-m4f.cmake" "-DDYNGEN_ARM_PREFIX=${ARM_PREFIX}"
    "-DDYNGEN_GENERATED_DIR=${arm_generated}" "-DDYNGEN_RUNTIME_DIR=${arm_runtime}"
    "-DDYNGEN_BUILTIN_DIR=${builtin_dir}")
run("building the firmware" "${CMAKE_COMMAND}" --build "${WORK}/arm" --parallel ${jobs})
set(elf "${WORK}/arm/puma600_firmware.elf")
string(TIMESTAMP t2 "%s")

# ---- run both, compare ----
# QEMU resets the core, which loads its stack pointer and reset vector from the image's vector
# table at 0; the image writes through semihosting and ends QEMU with SYS_EXIT, whose status is
# main's. The timeout only guards against a hang. -icount shift=0: virtual time advances 1 ns
# per instruction, which makes SysTick an instruction counter (firmware/instructions.hpp).
execute_process(COMMAND "${QEMU}" -machine mps2-an386 -nographic -semihosting -icount shift=0 -kernel "${elf}"
                INPUT_FILE /dev/null OUTPUT_FILE "${WORK}/firmware.txt" ERROR_VARIABLE err
                RESULT_VARIABLE rc TIMEOUT ${QEMU_TIMEOUT})
if(NOT rc EQUAL 0)
  file(READ "${WORK}/firmware.txt" out)
  message(FATAL_ERROR "dyngen firmware test: qemu-system-arm -machine mps2-an386 -kernel ${elf}: ${rc}\n"
                      "${err}\n--- its output (${WORK}/firmware.txt) ---\n${out}")
endif()
execute_process(COMMAND "${WORK}/host/puma600_host_reference" OUTPUT_FILE "${WORK}/host.txt" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dyngen firmware test: puma600_host_reference failed (${rc})")
endif()
string(TIMESTAMP t3 "%s")
execute_process(COMMAND "${WORK}/host/compare_torques" "${WORK}/host.txt" "${WORK}/firmware.txt" ${TOLERANCE_SCALE}
                RESULT_VARIABLE compared OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_out)
if(NOT compared EQUAL 0 AND NOT compared EQUAL 1)
  message(FATAL_ERROR "dyngen firmware test: compare_torques ${WORK}/host.txt ${WORK}/firmware.txt: ${compared}\n${compare_out}")
endif()
string(REGEX REPLACE "(^|\n)# error [^\n]*" "" compare_summary "${compare_out}")
string(REGEX REPLACE "^\n+" "" compare_summary "${compare_summary}")

# ---- each float function: .text size, op counts, calls, largest error, instructions per call ----
# nm -S gives a function's size, literal pool included; the image holds only what main calls.
# The calls of each float function come from its disassembly: sinf and cosf are expected with
# libm trigonometry, a double routine (__aeabi_d*, sin, cos) would mean a float twin computing
# in software double, with libm or with --trig builtin trigonometry.
execute_process(COMMAND "${ARM_PREFIX}nm" -S "${elf}" OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
execute_process(COMMAND "${ARM_PREFIX}size" "${elf}" OUTPUT_VARIABLE image_size)
string(REGEX REPLACE "\n$" "" image_size "${image_size}")
file(READ "${WORK}/firmware.txt" firmware_out)
# The counter's rate (instructions.hpp): a loop of 2,000,000 instructions must take 50,000 ticks
# of 40 instructions, to within the two counter reads; anything else means QEMU's -icount did not
# give one instruction per ns, and the counts below would be host time.
if(NOT firmware_out MATCHES "# calibration ([0-9]+) instructions in ([0-9]+) ticks: ([0-9]+) per tick")
  message(FATAL_ERROR "dyngen firmware test: no calibration line in ${WORK}/firmware.txt")
endif()
math(EXPR calibration_off "${CMAKE_MATCH_2} * 40 - ${CMAKE_MATCH_1}")
if(NOT CMAKE_MATCH_3 EQUAL 40 OR calibration_off GREATER 80 OR calibration_off LESS -80)
  message(FATAL_ERROR "dyngen firmware test: SysTick counted ${CMAKE_MATCH_2} ticks for ${CMAKE_MATCH_1} "
                      "instructions (${CMAKE_MATCH_3} per tick), not 1 per 40 instructions: is -icount shift=0 in effect?")
endif()
set(calibration "${CMAKE_MATCH_1} instructions in ${CMAKE_MATCH_2} ticks")
function(instructions out symbol)
  if(NOT firmware_out MATCHES "# instructions ${symbol} (-?[0-9]+)\n")
    message(FATAL_ERROR "dyngen firmware test: no instruction count of ${symbol} in ${WORK}/firmware.txt")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
function(largest_error out row)
  if(NOT compare_out MATCHES "# error ${row} ([0-9.e+-]+) ([0-9.e+-]+)\n")
    message(FATAL_ERROR "dyngen firmware test: compare_torques printed no error for ${row}")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  set(${out}_tolerance "${CMAKE_MATCH_2}" PARENT_SCOPE)
endfunction()
# .text bytes and sorted callees of symbol; a callee in `forbidden` (a regex) is a failure.
function(inspect bytes_out calls_out symbol forbidden)
  if(NOT symbols MATCHES "([0-9a-f]+) ([0-9a-f]+) [Tt] ${symbol}\n")
    message(FATAL_ERROR "dyngen firmware test: ${symbol} is not in ${elf}")
  endif()
  math(EXPR bytes "0x${CMAKE_MATCH_2}")
  execute_process(COMMAND "${ARM_PREFIX}objdump" -d --no-show-raw-insn "--disassemble=${symbol}" "${elf}"
                  OUTPUT_VARIABLE asm)
  string(REGEX MATCHALL "\tb[a-z.]*\t+[0-9a-f]+ <[A-Za-z_][A-Za-z0-9_]*>" branches "${asm}")
  set(calls "")
  foreach(b ${branches})
    string(REGEX REPLACE ".*<(.*)>" "\\1" callee "${b}")
    if(NOT callee STREQUAL symbol)
      list(APPEND calls "${callee}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES calls)
  list(SORT calls)
  foreach(callee ${calls})
    if(callee MATCHES "${forbidden}")
      set_property(GLOBAL APPEND PROPERTY bad_calls "${symbol} calls ${callee}")
    endif()
  endforeach()
  list(JOIN calls ", " calls)
  set(${bytes_out} "${bytes}" PARENT_SCOPE)
  set(${calls_out} "${calls}" PARENT_SCOPE)
endfunction()
# function (without puma600_) | generated file it is in | label; "*" after the file: also in the
# --trig builtin build.
set(rows
  "lagrange_euler_tau_f|lagrange_euler|Lagrange-Euler"
  "recursive_lagrange_tau_f|recursive_lagrange|recursive L-E 4x4"
  "recursive_lagrange_3x3_tau_f|recursive_lagrange_3x3|recursive L-E 3x3"
  "newton_euler_tau_f|newton_euler|N-E, base coordinates"
  "improved_newton_euler_tau_f|improved_newton_euler*|improved N-E"
  "lagrange_euler_tau_sc_f|lagrange_euler|Lagrange-Euler, sin/cos given"
  "recursive_lagrange_tau_sc_f|recursive_lagrange|recursive L-E 4x4, sin/cos given"
  "recursive_lagrange_3x3_tau_sc_f|recursive_lagrange_3x3|recursive L-E 3x3, sin/cos given"
  "newton_euler_tau_sc_f|newton_euler|N-E, base coordinates, sin/cos given"
  "improved_newton_euler_tau_sc_f|improved_newton_euler|improved N-E, sin/cos given"
  "lagrange_euler_inertia_matrix_f|lagrange_euler|D(q), from L-E"
  "lagrange_euler_coriolis_centrifugal_f|lagrange_euler|h(q, qd), from L-E"
  "lagrange_euler_coriolis_matrix_f|lagrange_euler|C(q, qd), from L-E"
  "lagrange_euler_gravity_f|lagrange_euler|G(q), from L-E"
  "inertia_matrix_f|inertia*|D(q), composite rigid body"
  "inverse_inertia_matrix_f|inertia*|D(q)^-1"
  "coriolis_centrifugal_f|bias*|h(q, qd), N-E"
  "gravity_f|bias*|g(q), N-E"
  "coriolis_matrix_f|bias*|C(q, qd), 1/2 dh/dqd"
  "forward_dynamics_f|forward_dynamics*|forward dynamics"
  "inverse_dynamics_derivatives_f|derivatives*|d tau / d(q, qd)"
  "forward_dynamics_derivatives_f|derivatives*|d qdd / d(q, qd, tau)"
  "regressor_f|regressor|Y(q, qd, qdd), 6 x 84"
  "base_regressor_f|regressor|Y_B(q, qd, qdd), 6 x 58"
  "base_parameters_f|regressor|pi_B = K pi"
  "improved_newton_euler_tau_p_f|improved_newton_euler_p|improved N-E, pi given"
  "improved_newton_euler_tau_p_sc_f|improved_newton_euler_p|improved N-E, pi, sin/cos given"
  "forward_dynamics_p_f|forward_dynamics_p|forward dynamics, pi given")
set(table "| function | | .text bytes | mul | add | div | sin | cos | instructions per call | builtin trig: .text bytes | builtin trig: instructions per call | largest error (tolerance) | calls |\n|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n")
set_property(GLOBAL PROPERTY bad_calls "")
# Every object of the builtin build (the default output, float only: so any double routine it
# needs is a float twin computing in software double), linked into the image or not.
if(builtin_dir)
  file(GLOB builtin_sources "${builtin_dir}/*.cpp")
  file(GLOB_RECURSE builtin_objects "${WORK}/arm/CMakeFiles/puma600_builtin_*.cpp.o"
       "${WORK}/arm/CMakeFiles/puma600_builtin_*.cpp.obj")
  list(LENGTH builtin_sources source_count)
  list(LENGTH builtin_objects object_count)
  if(NOT source_count EQUAL object_count OR source_count LESS 11)
    message(FATAL_ERROR "dyngen firmware test: ${object_count} objects of the builtin build for ${source_count} "
                        "sources in ${builtin_dir} (expected one each, at least 11)")
  endif()
  foreach(object ${builtin_objects})
    execute_process(COMMAND "${ARM_PREFIX}nm" -u "${object}" OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "dyngen firmware test: ${ARM_PREFIX}nm -u ${object} failed (${rc})")
    endif()
    string(REGEX MATCHALL "U [A-Za-z_][A-Za-z0-9_]*" needed "${undefined}")
    get_filename_component(object_name "${object}" NAME)
    foreach(u ${needed})
      string(SUBSTRING "${u}" 2 -1 u)
      if(u MATCHES "^__aeabi_d|^(sin|cos)$")
        set_property(GLOBAL APPEND PROPERTY bad_calls "${object_name} (--trig builtin, float only) needs ${u}")
      endif()
    endforeach()
  endforeach()
endif()
foreach(row ${rows})
  string(REPLACE "|" ";" row "${row}")
  list(GET row 0 fn)
  list(GET row 1 source)
  list(GET row 2 label)
  set(in_builtin OFF)
  if(source MATCHES "[*]$")
    string(REGEX REPLACE "[*]$" "" source "${source}")
    set(in_builtin ON)
  endif()
  set(symbol "puma600_${fn}")
  inspect(bytes calls "${symbol}" "^__aeabi_d|^(sin|cos)$")
  set(dir "${arm_generated}")
  if(source MATCHES "_p$")
    set(dir "${arm_runtime}")
  endif()
  file(READ "${dir}/puma600_${source}.cpp" text)
  if(NOT text MATCHES "// ops: ([0-9]+) mul, ([0-9]+) add, ([0-9]+) div, ([0-9]+) sin, ([0-9]+) cos\nextern \"C\" (void|int) ${symbol}\\(")
    message(FATAL_ERROR "dyngen firmware test: no // ops: line above ${symbol} in puma600_${source}.cpp")
  endif()
  set(ops "${CMAKE_MATCH_1} | ${CMAKE_MATCH_2} | ${CMAKE_MATCH_3} | ${CMAKE_MATCH_4} | ${CMAKE_MATCH_5}")
  instructions(count "${symbol}")
  string(REGEX REPLACE "_f$" "" error_row "${fn}")
  largest_error(error "${error_row}")
  set(error_text "${error} (${error_tolerance})")
  set(builtin_bytes "–")
  set(builtin_count "–")
  if(in_builtin AND builtin_dir)
    # No double either (issue #14). sinf and cosf stay as calls: the kernel's fallback beyond
    # |q| > 1.25e4 rad, inf and NaN (runtime/include/dyngen/sincos.hpp), which no state here takes.
    inspect(builtin_bytes builtin_calls "puma600_builtin_${fn}" "^__aeabi_d|^(sin|cos)$")
    instructions(builtin_count "puma600_builtin_${fn}")
    largest_error(builtin_error "builtin:${error_row}")
    set(error_text "${error} (${error_tolerance}); builtin ${builtin_error}")
    if(fn STREQUAL "improved_newton_euler_tau_f")
      set(tau_count "${count}")
      set(tau_builtin_count "${builtin_count}")
    endif()
  endif()
  string(APPEND table "| `${symbol}` | ${label} | ${bytes} | ${ops} | ${count} | ${builtin_bytes} | ${builtin_count} | ${error_text} | ${calls} |\n")
  if(fn STREQUAL "improved_newton_euler_tau_sc_f")
    set(tau_sc_count "${count}")
  endif()
endforeach()
# Issue #14's target: the joint trigonometry with builtin at most half of libm's. What the
# trigonometry costs is the function minus its _sc twin, which takes sin and cos as inputs and is
# otherwise the same code (the same temporaries, the same arithmetic).
if(builtin_dir AND tau_count AND tau_builtin_count AND tau_sc_count)
  math(EXPR trig_libm "${tau_count} - ${tau_sc_count}")
  math(EXPR trig_builtin "${tau_builtin_count} - ${tau_sc_count}")
  math(EXPR trig_percent "(100 * ${trig_builtin} + ${trig_libm} / 2) / ${trig_libm}")
  math(EXPR builtin_percent "(100 * ${tau_builtin_count} + ${tau_count} / 2) / ${tau_count}")
  math(EXPR sc_percent "(100 * ${tau_sc_count} + ${tau_count} / 2) / ${tau_count}")
  set(builtin_ratio "The joint trigonometry of `puma600_improved_newton_euler_tau_f` (4 angles; the function's instructions minus those of `_tau_sc_f`, the same code with sin and cos given): ${trig_builtin} instructions per call with builtin trig, ${trig_percent} % of the ${trig_libm} with libm's sinf and cosf (issue #14's target: at most 50 %). The whole function: ${tau_builtin_count} against ${tau_count} instructions, ${builtin_percent} %; no trigonometry could take it below the ${tau_sc_count} of `_tau_sc_f` (${sc_percent} %).")
endif()
get_property(bad_calls GLOBAL PROPERTY bad_calls)
if(NOT builtin_dir)
  set(builtin_ratio "The --trig builtin build was left out (no -DDYNGEN=<dyngen>).")
endif()
math(EXPR host_s "${t1} - ${t0}")
math(EXPR arm_s "${t2} - ${t1}")
math(EXPR run_s "${t3} - ${t2}")
execute_process(COMMAND "${ARM_GXX}" --version OUTPUT_VARIABLE gcc_version)
string(REGEX REPLACE "\n.*" "" gcc_version "${gcc_version}")
# Paths in the report relative to the repository, so that it does not depend on the checkout.
get_filename_component(source_root "${FIRMWARE_DIR}/.." ABSOLUTE)
file(RELATIVE_PATH generated_shown "${source_root}" "${arm_generated}")
if(DYNGEN)
  set(libm_text "Libm trig: the arm generated with `--trig libm` (into the test's `WORK/libm`; dyngen's default is builtin). ")
else()
  set(libm_text "The image's functions as ${generated_shown} holds them, with its trigonometry (no DYNGEN given). ")
endif()
string(REPLACE "${elf}" "puma600_firmware.elf" image_size "${image_size}")
string(CONCAT report "# puma600 float functions on a Cortex-M4F\n\n"
  "${gcc_version}; `-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2`, with "
  "`-std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti`; "
  "sizes from `arm-none-eabi-nm -S` of the linked image (literal pools included); op counts from "
  "the `// ops:` comment of each function in the code compiled. "
  "Instructions per call: executed under QEMU 7.2 `-icount shift=0`, counted by SysTick "
  "(calibrated: ${calibration}), averaged over 96 calls (states 2-7 of `firmware/main.cpp`, 16 times), "
  "minus the same loop around an empty call; instructions, not cycles (`firmware/README.md`). "
  "${libm_text}Builtin trig: the same arm generated with `--trig builtin` (improved N-E and the dynamics family). "
  "Largest error: |float - double| relative to the output's full scale over the states, the worst "
  "of the function's outputs and states (`firmware/compare.cpp`), with the tolerance the test "
  "allows.\n\n${table}\n${builtin_ratio}\n\n"
  "Whole image (with newlib's printf and libm):\n\n```\n${image_size}\n```\n\n"
  "Under QEMU mps2-an386, compared with the host's double results: ${compare_summary}")
file(WRITE "${WORK}/firmware_sizes.md" "${report}")
message("${table}\n${builtin_ratio}\n${image_size}\n\n${compare_out}"
        "host build ${host_s} s, firmware build ${arm_s} s, QEMU and host runs ${run_s} s; "
        "outputs in ${WORK}: firmware.txt, host.txt, firmware_sizes.md")

if(bad_calls)
  list(JOIN bad_calls "\n  " text)
  message(FATAL_ERROR "dyngen firmware test: float functions calling double routines:\n  ${text}")
endif()
if(NOT compared EQUAL 0)
  message(FATAL_ERROR "dyngen firmware test: the firmware's float results differ from the host's double results "
                      "(${WORK}/firmware.txt, ${WORK}/host.txt)")
endif()
message("dyngen firmware test: passed")
