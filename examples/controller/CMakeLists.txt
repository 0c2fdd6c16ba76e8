# A user's project: a controller that links the PUMA-600 torque functions, generated at build
# time by an installed dyngen. Build: cmake -S . -B build -DCMAKE_PREFIX_PATH=<dyngen prefix>
cmake_minimum_required(VERSION 3.16)
project(dyngen_controller_example LANGUAGES CXX)

find_package(dyngen 0.1 REQUIRED)

# Another copy of the arm works too, as long as its name inside stays "puma600" (main.cpp calls
# puma600_*).
set(PUMA600_ROBOT_FILE "${CMAKE_CURRENT_SOURCE_DIR}/../../robots/puma600.toml" CACHE FILEPATH
    "The PUMA-600 robot file")
# The defaults: the improved Newton-Euler torques and the dynamics family (D(q), forward dynamics, ...).
dyngen_add_robot(TARGET puma600_dynamics ROBOT "${PUMA600_ROBOT_FILE}" SCALAR both)

add_executable(controller main.cpp)
set_target_properties(controller PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_link_libraries(controller PRIVATE puma600_dynamics)
