# Real URDF arms of ../shared/urdf/corpus (other people's files, never copied into the repository):
# each accepted chain is generated into the build tree, compiled with the firmware flags, and its
# torques are held to a urdfdom -> KDL tree by test_urdf_corpus.cpp. Included by tests/CMakeLists.txt.
#
# name|file|options|kind. Every chain is generated as a user would: `dyngen generate` with
# default options (every formulation, the dynamics family and the regressor, friction as the file
# says), so that each of the 18 generates in one try (issue #12), and every file it writes is
# compiled with the firmware's warning flags (strict_flags, -Werror). What is linked into the
# test and held to the oracle depends on the kind: "family" links all of it (a 6-joint industrial
# arm with rotated origins, UR10; a humanoid's arm with joints off the chain ignored and locked,
# iCub; the smallest chain, the double pendulum); "torque" links the five formulations, and
# compiles the family and the regressor into an object library that nothing links, at the
# firmware's -O2 (where GCC's flow warnings, such as -Warray-bounds, run). Lagrange-Euler's file
# is compiled at -O0, as for the arms of robots/ (tests/CMakeLists.txt, lagrange_euler_at_o0): at
# -O2 it takes 20 s (6 joints) to 106 s (iCub's 7) per arm.
set(corpus_dir ${PROJECT_SOURCE_DIR}/../shared/urdf/corpus)
set(corpus_arms
  "ur3|erd_ur3.urdf||torque"
  "ur10|erd_ur10.urdf||family"
  "baxter|erd_baxter.urdf|--base torso --tip left_wrist --lock l_gripper_l_finger_joint=0 --lock l_gripper_r_finger_joint=0|torque"
  "pr2|erd_pr2.urdf|--base torso_lift_link --tip r_wrist_roll_link --lock-rest 0|torque"
  "iCub|erd_icub.urdf|--base chest --tip l_hand --lock-rest 0|family"
  "bravo7_no_ee|erd_bravo7.urdf||torque"
  "robot_2dof_planar|erd_double_pendulum.urdf||family"
  "fingeredu|erd_finger_edu.urdf||torque"
  "abb_irb120_3_58|ufd_abb_irb120.urdf||torque"
  "AL5D|ufd_al5d.urdf||torque"
  "fetch|ufd_fetch.urdf|--base torso_lift_link --lock-rest 0|torque"
  "j2n7s300|ufd_jaco_j2n7s300.urdf|--tip j2n7s300_link_7 --lock-rest 0|torque"
  "open_manipulator|ufd_open_manipulator.urdf|--tip link5 --lock gripper=0 --lock gripper_sub=0|torque"
  "QARM|ufd_qarm.urdf||torque"
  "lwa4p|ufd_schunk_lwa4p.urdf||torque"
  "ur10e_robot|ufd_ur10e.urdf||torque"
  "wx250s|ufd_wx250s.urdf|--tip /gripper_link --lock gripper=0 --lock left_finger=0.015 --lock right_finger=-0.015|torque"
  "yumi|ufd_yumi.urdf|--tip yumi_link_7_l --lock-rest 0|torque")
# Chains whose D(q) is singular (a last link with no inertia about its joint, and no armature):
# dyngen generates no D^-1, forward dynamics or their derivatives for them, and says why.
set(singular_arms AL5D)
if(NOT EXISTS ${corpus_dir}/README.md)
  message(STATUS "../shared/urdf/corpus not found: the URDF corpus tests skip")
  set(corpus_arms "")
endif()
if(DYNGEN_TEST_ARMS)  # the sanitizer build: only the corpus arms it names
  set(kept "")
  foreach(arm ${corpus_arms})
    string(REGEX MATCH "^[^|]*" name "${arm}")
    if(name IN_LIST DYNGEN_TEST_ARMS)
      list(APPEND kept "${arm}")
    endif()
  endforeach()
  set(corpus_arms ${kept})
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(CORPUS_INCLUDES "")
set(CORPUS_ENTRIES "")
set(corpus_libraries "")
foreach(arm ${corpus_arms})
  string(REGEX MATCH "^([^|]*)[|]([^|]*)[|]([^|]*)[|](.*)$" matched "${arm}")
  set(robot ${CMAKE_MATCH_1})
  set(file ${corpus_dir}/${CMAKE_MATCH_2})
  set(option_text "${CMAKE_MATCH_3}")
  set(kind ${CMAKE_MATCH_4})
  separate_arguments(options UNIX_COMMAND "${option_text}")
  set(out ${CMAKE_CURRENT_BINARY_DIR}/corpus/${robot})
  set(sources "")
  set(unlinked "")  # compiled, not linked: the "torque" kind's family, regressor and L-E
  set(friction true)
  set(family "")
  foreach(f regressor inertia bias forward_dynamics derivatives)
    if(NOT (f STREQUAL "forward_dynamics" AND robot IN_LIST singular_arms))
      list(APPEND family ${out}/${robot}_${f}.cpp)
    endif()
  endforeach()
  if(kind STREQUAL "family")
    list(APPEND sources ${family})
  else()
    set(unlinked ${family})
  endif()
  foreach(f ${formulations})
    list(APPEND sources ${out}/${robot}_${f}.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${sources} ${unlinked} ${out}/${robot}_dynamics.h
    COMMAND dyngen generate ${file} ${options} --out ${out} --quiet
    DEPENDS dyngen ${file}
    COMMENT "Generating the corpus arm ${robot}"
    VERBATIM)
  add_library(corpus_${robot} STATIC ${sources})
  set_target_properties(corpus_${robot} PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
  target_compile_options(corpus_${robot} PRIVATE ${strict_flags})
  target_include_directories(corpus_${robot} PUBLIC ${out})
  list(APPEND corpus_libraries corpus_${robot})
  lagrange_euler_at_o0(${out}/${robot}_lagrange_euler.cpp)  # tests/CMakeLists.txt says why
  if(unlinked)
    add_library(corpus_${robot}_unlinked OBJECT ${unlinked})
    set_target_properties(corpus_${robot}_unlinked PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
    target_compile_options(corpus_${robot}_unlinked PRIVATE ${strict_flags} -O2)
    target_include_directories(corpus_${robot}_unlinked PRIVATE ${out})
    add_dependencies(corpus_${robot}_unlinked corpus_${robot})  # one target runs the generation
  endif()
  string(APPEND CORPUS_INCLUDES "#include \"${robot}_dynamics.h\"\n")
  # The test's own reading of the options: base, tip, locks, --lock-rest.
  set(base "")
  set(tip "")
  set(locks "")
  set(rest "false, 0")
  set(previous "")
  foreach(o ${options})
    if(previous STREQUAL "--base")
      set(base ${o})
    elseif(previous STREQUAL "--tip")
      set(tip ${o})
    elseif(previous STREQUAL "--lock-rest")
      set(rest "true, ${o}")
    elseif(previous STREQUAL "--lock" AND o MATCHES "^(.+)=(.+)$")
      string(APPEND locks "{\"${CMAKE_MATCH_1}\", ${CMAKE_MATCH_2}}, ")
    endif()
    set(previous ${o})
  endforeach()
  string(TOUPPER ${robot} macro)
  set(tau "")
  foreach(f ${formulations})
    string(APPEND tau "${robot}_${f}_tau, ")
  endforeach()
  string(APPEND CORPUS_ENTRIES
    "      {\"${robot}\", \"${file}\", \"${base}\", \"${tip}\", {${locks}}, ${rest}, ${friction}, ${macro}_DOF,\n"
    "       {${tau}}, ${macro}_JOINT_NAMES, ${macro}_BASE_LINK, ${macro}_TIP_LINK},\n")
endforeach()
configure_file(corpus_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/corpus_registry.cpp @ONLY)
add_executable(dyngen_corpus_tests test_urdf_corpus.cpp ${CMAKE_CURRENT_BINARY_DIR}/corpus_registry.cpp)
target_compile_options(dyngen_corpus_tests PRIVATE -Wall -Wextra)
target_compile_definitions(dyngen_corpus_tests PRIVATE DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DYNGEN_CORPUS_DIR="${corpus_dir}" DYNGEN_BINARY="$<TARGET_FILE:dyngen>")
if(DYNGEN_TEST_ARMS)
  target_compile_definitions(dyngen_corpus_tests PRIVATE DYNGEN_TEST_ARMS_LIMITED)
endif()
target_include_directories(dyngen_corpus_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(dyngen_corpus_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(dyngen_corpus_tests PRIVATE dyngen::urdf ${corpus_libraries} GTest::gtest_main
  ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
gtest_discover_tests(dyngen_corpus_tests DISCOVERY_TIMEOUT 60)
