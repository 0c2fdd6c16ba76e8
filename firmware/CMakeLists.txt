# The PUMA-600 torque functions on a Cortex-M4F, and their host reference. One project, two builds:
#   with -DCMAKE_TOOLCHAIN_FILE=cortex-m4f.cmake: puma600_firmware.elf, the float twins on the
#     bare-metal mps2-an386 under QEMU;
#   without: puma600_host_reference (the double functions, same main.cpp) and compare_torques.
# run_firmware_test.cmake drives both; see firmware/README.md.
cmake_minimum_required(VERSION 3.25)
project(dyngen_firmware LANGUAGES C CXX)

set(DYNGEN_GENERATED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../generated/puma600" CACHE PATH
    "Directory holding puma600_dynamics.h and the generated puma600_*.cpp")
set(DYNGEN_RUNTIME_DIR "${DYNGEN_GENERATED_DIR}" CACHE PATH
    "Directory holding puma600_dynamics_p.h and puma600_{improved_newton_euler,forward_dynamics}_p.cpp")
set(DYNGEN_BUILTIN_DIR "" CACHE PATH
    "Directory holding puma600_builtin_*: the arm generated with --trig builtin (firmware only; empty: none)")
# Lagrange-Euler first: its file takes most of the build, and in a parallel build it starts first.
set(formulations lagrange_euler recursive_lagrange recursive_lagrange_3x3 newton_euler improved_newton_euler)
set(generated_sources "")
foreach(f ${formulations} regressor inertia bias forward_dynamics derivatives)
  list(APPEND generated_sources "${DYNGEN_GENERATED_DIR}/puma600_${f}.cpp")
endforeach()
foreach(f improved_newton_euler forward_dynamics)
  list(APPEND generated_sources "${DYNGEN_RUNTIME_DIR}/puma600_${f}_p.cpp")
endforeach()

# The project's firmware flags (tests/CMakeLists.txt: strict_flags), here for every source; -O2
# explicitly, so that no build type adds its own optimisation level.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_EXTENSIONS OFF)
add_compile_options(-O2 -Wall -Wextra -Wpedantic -Wconversion -Werror
                    "$<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions;-fno-rtti>")
include_directories("${DYNGEN_GENERATED_DIR}")
# Only main.cpp includes the other headers (each generated file finds its own beside it); kept off
# the generated sources, whose flags then stay those of the sources themselves.
set_property(SOURCE main.cpp APPEND PROPERTY INCLUDE_DIRECTORIES "${DYNGEN_RUNTIME_DIR}")

if(CMAKE_CROSSCOMPILING)
  # One section per function: the linker drops what main does not call (the double functions),
  # and each function's size is its symbol's size.
  add_compile_options(-ffunction-sections -fdata-sections)
  add_executable(puma600_firmware.elf main.cpp startup.c ${generated_sources})
  target_compile_definitions(puma600_firmware.elf PRIVATE DYNGEN_FIRMWARE)
  # Compile time only: GCC 12 spends most of the ARM build in the RTL combine pass of the float
  # Lagrange-Euler's three long functions (-ftime-report); combining at most 2 instructions
  # instead of 4 cuts that file from over 3 min to ~90 s of CPU, and its object code is the same
  # byte for byte (checked: firmware/README.md), so what the test measures is what -O2 gives.
  # (If a GCC upgrade made it differ, the test would still pass but measure other code: compare
  # the objects again then.)
  set_property(SOURCE "${DYNGEN_GENERATED_DIR}/puma600_lagrange_euler.cpp" APPEND PROPERTY COMPILE_OPTIONS
               --param=max-combine-insns=2)
  if(DYNGEN_BUILTIN_DIR)
    # The arm but Lagrange-Euler, float only (run_firmware_test.cmake checks every object for
    # software double); main runs what computes trigonometry of it, the improved N-E and the
    # family, and the linker drops the rest.
    foreach(f recursive_lagrange recursive_lagrange_3x3 newton_euler improved_newton_euler regressor inertia bias
              forward_dynamics derivatives improved_newton_euler_p forward_dynamics_p)
      target_sources(puma600_firmware.elf PRIVATE "${DYNGEN_BUILTIN_DIR}/puma600_builtin_${f}.cpp")
    endforeach()
    set_property(SOURCE main.cpp APPEND PROPERTY INCLUDE_DIRECTORIES "${DYNGEN_BUILTIN_DIR}")
    set_property(SOURCE main.cpp APPEND PROPERTY COMPILE_DEFINITIONS DYNGEN_BUILTIN)
  endif()
  # rdimon.specs: newlib with librdimon, whose system calls are semihosting. -nostartfiles:
  # startup.c instead of rdimon's crt0.
  set(linker_script "${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld")
  target_link_options(puma600_firmware.elf PRIVATE --specs=rdimon.specs -nostartfiles -T "${linker_script}"
                      -Wl,--gc-sections -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/puma600_firmware.map)
  set_target_properties(puma600_firmware.elf PROPERTIES LINK_DEPENDS "${linker_script}")
else()
  add_executable(puma600_host_reference main.cpp ${generated_sources})
  add_executable(compare_torques compare.cpp)
endif()
