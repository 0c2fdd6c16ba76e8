# CMake toolchain file: ARM Cortex-M4F, bare metal, Debian's gcc-arm-none-eabi with newlib.
#   cmake -S firmware -B BUILD -DCMAKE_TOOLCHAIN_FILE=firmware/cortex-m4f.cmake
# DYNGEN_ARM_PREFIX (default arm-none-eabi-, found on PATH) may give the tools' full path prefix,
# e.g. /usr/bin/arm-none-eabi-.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

if(NOT DYNGEN_ARM_PREFIX)
  set(DYNGEN_ARM_PREFIX arm-none-eabi-)
endif()
set(CMAKE_C_COMPILER ${DYNGEN_ARM_PREFIX}gcc)
set(CMAKE_CXX_COMPILER ${DYNGEN_ARM_PREFIX}g++)
# CMake's compiler checks run in a project of their own, which reads this file again.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES DYNGEN_ARM_PREFIX)

# The single-precision FPU of the Cortex-M4F, with floats passed in FPU registers. CMake puts
# these on the link line too, where they select newlib's thumb/v7e-m+fp/hard multilib.
set(DYNGEN_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${DYNGEN_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${DYNGEN_CPU_FLAGS}")

# The compiler checks would link a test program, which cannot work without the firmware's
# start-up code and linker script; they build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
