# Builds the float torque functions for a Cortex-M4F, runs them under QEMU (mps2-an386, with
# semihosting), and compares what they print with the host's double results; reports each
# function's .text size and op counts.
#
#   cmake [-DARM_GXX=<arm-none-eabi-g++>] [-DQEMU=<qemu-system-arm>] [-DHOST_CXX=<c++>]
#         [-DGENERATED=<dir with puma600_*.cpp>] [-DWORK=<scratch dir>] [-DTOLERANCE=1e-3]
#         [-DQEMU_TIMEOUT=<s>] -P firmware/run_firmware_test.cmake
# GENERATED defaults to the committed generated/puma600, WORK to ./build-firmware.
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
if(NOT TOLERANCE)
  set(TOLERANCE 1e-3)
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
foreach(f puma600_dynamics.h puma600_lagrange_euler.cpp)
  if(NOT EXISTS "${GENERATED}/${f}")
    message(FATAL_ERROR "dyngen firmware test: ${GENERATED}/${f} does not exist")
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

# ---- host: the double reference and the comparison ----
set(host_options "")
if(HOST_CXX)
  list(APPEND host_options "-DCMAKE_CXX_COMPILER=${HOST_CXX}")
endif()
run("configuring the host build" "${CMAKE_COMMAND}" -S "${FIRMWARE_DIR}" -B "${WORK}/host"
    "-DDYNGEN_GENERATED_DIR=${GENERATED}" ${host_options})
run("building the host reference" "${CMAKE_COMMAND}" --build "${WORK}/host")
string(TIMESTAMP t1 "%s")

# ---- the Cortex-M4F image ----
run("configuring the firmware build" "${CMAKE_COMMAND}" -S "${FIRMWARE_DIR}" -B "${WORK}/arm"
    "-DCMAKE_TOOLCHAIN_FILE=${FIRMWARE_DIR}/cortex-m4f.cmake" "-DDYNGEN_ARM_PREFIX=${ARM_PREFIX}"
    "-DDYNGEN_GENERATED_DIR=${GENERATED}")
run("building the firmware" "${CMAKE_COMMAND}" --build "${WORK}/arm")
set(elf "${WORK}/arm/puma600_firmware.elf")
string(TIMESTAMP t2 "%s")

# ---- run both, compare ----
# QEMU resets the core, which loads its stack pointer and reset vector from the image's vector
# table at 0; the image writes through semihosting and ends QEMU with SYS_EXIT, whose status is
# main's. The timeout only guards against a hang.
execute_process(COMMAND "${QEMU}" -machine mps2-an386 -nographic -semihosting -kernel "${elf}"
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
execute_process(COMMAND "${WORK}/host/compare_torques" "${WORK}/host.txt" "${WORK}/firmware.txt" ${TOLERANCE}
                RESULT_VARIABLE compared OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_out)

# ---- .text size of each function in the image, beside its op counts ----
# nm -S gives a function's size, literal pool included; the image holds only what main calls.
# The calls of each float function come from its disassembly: sinf and cosf are expected, a
# double routine (__aeabi_d*, sin, cos) would mean a float twin computing in software double.
execute_process(COMMAND "${ARM_PREFIX}nm" -S "${elf}" OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
execute_process(COMMAND "${ARM_PREFIX}size" "${elf}" OUTPUT_VARIABLE image_size)
string(REGEX REPLACE "\n$" "" image_size "${image_size}")
set(rows
  "lagrange_euler_tau_f|lagrange_euler|Lagrange-Euler"
  "recursive_lagrange_tau_f|recursive_lagrange|recursive L-E 4x4"
  "recursive_lagrange_3x3_tau_f|recursive_lagrange_3x3|recursive L-E 3x3"
  "newton_euler_tau_f|newton_euler|N-E, base coordinates"
  "improved_newton_euler_tau_f|improved_newton_euler|improved N-E"
  "lagrange_euler_inertia_matrix_f|lagrange_euler|D(q), from L-E"
  "lagrange_euler_coriolis_centrifugal_f|lagrange_euler|h(q, qd), from L-E"
  "lagrange_euler_gravity_f|lagrange_euler|G(q), from L-E"
  "inertia_matrix_f|inertia|D(q), composite rigid body"
  "inverse_inertia_matrix_f|inertia|D(q)^-1"
  "coriolis_centrifugal_f|bias|h(q, qd), N-E"
  "gravity_f|bias|g(q), N-E"
  "coriolis_matrix_f|bias|C(q, qd), N-E on dual numbers"
  "forward_dynamics_f|forward_dynamics|forward dynamics"
  "inverse_dynamics_derivatives_f|derivatives|d tau / d(q, qd)"
  "forward_dynamics_derivatives_f|derivatives|d qdd / d(q, qd, tau)")
set(table "| function | | .text bytes | mul | add | div | sin | cos | calls |\n|---|---|--:|--:|--:|--:|--:|--:|---|\n")
set(bad_calls "")
foreach(row ${rows})
  string(REPLACE "|" ";" row "${row}")
  list(GET row 0 fn)
  list(GET row 1 source)
  list(GET row 2 label)
  set(symbol "puma600_${fn}")
  if(NOT symbols MATCHES "([0-9a-f]+) ([0-9a-f]+) [Tt] ${symbol}\n")
    message(FATAL_ERROR "dyngen firmware test: ${symbol} is not in ${elf}")
  endif()
  math(EXPR bytes "0x${CMAKE_MATCH_2}")
  file(READ "${GENERATED}/puma600_${source}.cpp" text)
  if(NOT text MATCHES "// ops: ([0-9]+) mul, ([0-9]+) add, ([0-9]+) div, ([0-9]+) sin, ([0-9]+) cos\nextern \"C\" (void|int) ${symbol}\\(")
    message(FATAL_ERROR "dyngen firmware test: no // ops: line above ${symbol} in puma600_${source}.cpp")
  endif()
  set(ops "${CMAKE_MATCH_1} | ${CMAKE_MATCH_2} | ${CMAKE_MATCH_3} | ${CMAKE_MATCH_4} | ${CMAKE_MATCH_5}")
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
    if(callee MATCHES "^__aeabi_d|^(sin|cos)$")
      list(APPEND bad_calls "${symbol} calls ${callee}")
    endif()
  endforeach()
  list(JOIN calls ", " calls)
  string(APPEND table "| `${symbol}` | ${label} | ${bytes} | ${ops} | ${calls} |\n")
endforeach()
math(EXPR host_s "${t1} - ${t0}")
math(EXPR arm_s "${t2} - ${t1}")
math(EXPR run_s "${t3} - ${t2}")
execute_process(COMMAND "${ARM_GXX}" --version OUTPUT_VARIABLE gcc_version)
string(REGEX REPLACE "\n.*" "" gcc_version "${gcc_version}")
string(CONCAT report "# puma600 float torque functions on a Cortex-M4F\n\n"
  "${gcc_version}; `-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2`, with "
  "`-std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Werror -fno-exceptions -fno-rtti`; "
  "sizes from `arm-none-eabi-nm -S` of the linked image (literal pools included); op counts from "
  "the `// ops:` comment of each function in ${GENERATED}.\n\n${table}\n"
  "Whole image (with newlib's printf and libm):\n\n```\n${image_size}\n```\n\n"
  "Under QEMU mps2-an386, compared with the host's double results: ${compare_out}")
file(WRITE "${WORK}/firmware_sizes.md" "${report}")
message("${table}\n${image_size}\n\n${compare_out}"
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
