# The URDF side of the command line, and --friction on both kinds of file.
# Usage: cmake -DDYNGEN=... -DSOURCE=... -DWORK=... -P command_line_urdf.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failures "")

# run(<name> <expected: ok|fail> <stderr regex or ""> args...): runs dyngen in SOURCE.
macro(run name expect pattern)
  execute_process(COMMAND "${DYNGEN}" ${ARGN} WORKING_DIRECTORY "${SOURCE}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if("${expect}" STREQUAL "ok" AND NOT rc EQUAL 0)
    list(APPEND failures "${name}: exit ${rc}, expected 0: ${err}")
  elseif("${expect}" STREQUAL "fail" AND (rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$"))
    list(APPEND failures "${name}: exit ${rc}, expected an error")
  endif()
  if(NOT "${pattern}" STREQUAL "" AND NOT "${err}" MATCHES "${pattern}")
    list(APPEND failures "${name}: stderr does not match '${pattern}': ${err}")
  endif()
endmacro()
macro(expect_out name pattern)
  if(NOT "${out}" MATCHES "${pattern}")
    list(APPEND failures "${name}: stdout does not match '${pattern}': ${out}")
  endif()
endmacro()
macro(expect_nothing_written name dir)
  if(EXISTS "${dir}")
    list(APPEND failures "${name}: a failed run wrote ${dir}")
  endif()
endmacro()

set(skew tests/data/urdf/skew_arm.urdf)

# --friction: check prints each joint's viscous and Coulomb values, as the model keeps them.
run(friction_all ok "" check robots/puma560.toml)
expect_out(friction_all "[(]--friction all[)].*\n +1 +5[.]80182 +24[.]7314 +-27[.]2358\n")
run(friction_viscous ok "" check robots/puma560.toml --friction viscous)
expect_out(friction_viscous "\n +1 +5[.]80182 +0 +0\n")
run(friction_none ok "" check ${skew} --lock side_joint=0.7 --friction none)
expect_out(friction_none "\n +1 j1 +0 +0 +0\n")
run(friction_bad fail "friction" check robots/puma560.toml --friction some)
# eval: no friction changes the torques at qd != 0 (puma560 has viscous and Coulomb friction).
set(state --formulation improved_newton_euler --q 0.1,0.2,0.3,0.4,0.5,0.6 --qd 0.7,-0.5,0.3,-0.2,0.9,-1.1 --qdd 0,0,0,0,0,0)
run(eval_all ok "" eval robots/puma560.toml ${state})
set(with_friction "${out}")
run(eval_none ok "" eval robots/puma560.toml ${state} --friction none)
if(with_friction STREQUAL out)
  list(APPEND failures "eval --friction none: the same torques as with friction: ${out}")
endif()
run(ops_none ok "" ops tests/data/arms/one_joint.toml --friction none)  # one joint: ops generates every formulation
run(simulate_none ok "" simulate robots/puma560.toml --friction none --duration 0.01 --out "${WORK}/sim.csv")

# The URDF's link frames and what was lumped, in check; the frames in generate too.
run(check_skew ok "" check ${skew} --lock side_joint=0.7)
expect_out(check_skew "link frames: dyngen's frame i in the URDF frame of link i")
expect_out(check_skew "\n +0 world +[(]base[)]")
expect_out(check_skew "\n +2 l2 +j2 ")
expect_out(check_skew "lumped:.*\n +2 l2 +2[.]4 kg in all, 3 URDF link[(]s[)]")
expect_out(check_skew "[+] bracket +0[.]4 +fixed joint 'fix'")
expect_out(check_skew "[+] side +0[.]3 +joint 'side_joint' locked at 0[.]7")

# Off the chain: one error with a --lock list; --lock-rest fixes them all.
run(off_chain fail "skew_arm.urdf:[0-9]+: 1 joint[(]s[)] off the chain .* side_joint; add --lock side_joint=0 " check ${skew} --tip l4)
run(off_chain_generate fail "side_joint" generate ${skew} --tip l4 --out "${WORK}/off" --quiet)
expect_nothing_written(off_chain_generate "${WORK}/off")
run(lock_rest ok "--lock-rest fixed 1 joint[(]s[)] at 0[.]7: side_joint" check ${skew} --tip l4 --lock-rest 0.7)
run(lock_rest_bad fail "--lock-rest: 'x' is not a finite number" check ${skew} --tip l4 --lock-rest x)
run(lock_rest_toml fail "apply to URDF files only" check robots/puma600.toml --lock-rest 0)

# A --lock outside the joint's <limit>: a warning, with --strict an error.
run(lock_limit ok "warning: .*skew_arm.urdf:[0-9]+: joint 'side_joint': --lock position 99 is outside its <limit> [[]-3, 3[]]"
    check ${skew} --lock side_joint=99)
run(lock_limit_strict fail "joint 'side_joint': --lock position 99 is outside its <limit>.*strict" check ${skew}
    --lock side_joint=99 --strict)
run(lock_limit_generate fail "outside its <limit>" generate ${skew} --lock side_joint=99 --strict --out "${WORK}/limit" --quiet)
expect_nothing_written(lock_limit_generate "${WORK}/limit")

# The kind of file from its content, any extension; a xacro file is told to run xacro.
file(COPY_FILE "${SOURCE}/${skew}" "${WORK}/skew_arm.xml")
run(urdf_as_xml ok "" check "${WORK}/skew_arm.xml" --lock side_joint=0)
expect_out(urdf_as_xml "skew_arm: 4 joints, URDF chain")
file(WRITE "${WORK}/arm.urdf.xacro" "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"a\">\n<xacro:include filename=\"x.xacro\"/>\n</robot>\n")
run(xacro fail "arm.urdf.xacro: a xacro file, not a URDF: run xacro first" check "${WORK}/arm.urdf.xacro")
run(xacro_generate fail "run xacro first" generate "${WORK}/arm.urdf.xacro" --out "${WORK}/xacro" --quiet)
expect_nothing_written(xacro_generate "${WORK}/xacro")
file(COPY_FILE "${SOURCE}/robots/puma600.toml" "${WORK}/puma600.robot")
run(toml_any_extension ok "" check "${WORK}/puma600.robot")
expect_out(toml_any_extension "puma600: 6 joints, standard")

# generate: the header names the URDF joints and links; frames on stderr.
run(generate_skew ok "link frames:" generate ${skew} --lock side_joint=0.7 --friction none --formulation improved_newton_euler
    --extra none --out "${WORK}/skew")
file(READ "${WORK}/skew/skew_arm_dynamics.h" header)
if(NOT header MATCHES "#define SKEW_ARM_JOINT_NAMES [{]\"j1\", \"j2\", \"j3\", \"j4\"[}]\n#define SKEW_ARM_BASE_LINK \"world\"\n#define SKEW_ARM_TIP_LINK \"l4\"\n")
  list(APPEND failures "generate_skew: the header does not name the joints and links:\n${header}")
endif()
if(NOT header MATCHES "regenerate +dyngen generate tests/data/urdf/skew_arm.urdf --lock side_joint=0.7 --friction none")
  list(APPEND failures "generate_skew: the regenerate line lacks the options:\n${header}")
endif()
file(READ "${SOURCE}/generated/puma600/puma600_dynamics.h" toml_header)
if(toml_header MATCHES "JOINT_NAMES")
  list(APPEND failures "a robot file's header names URDF joints")
endif()

# A real arm with many joints off the chain (PR2's right arm): all named in one run.
set(pr2 "${SOURCE}/../shared/urdf/corpus/erd_pr2.urdf")
if(EXISTS "${pr2}")
  run(pr2_check fail "erd_pr2.urdf:[0-9]+: [0-9]+ joint[(]s[)] off the chain from 'torso_lift_link' to 'r_wrist_roll_link'"
      check "${pr2}" --base torso_lift_link --tip r_wrist_roll_link)
  foreach(j r_gripper_l_finger_joint r_gripper_r_finger_joint r_gripper_l_parallel_root_joint r_gripper_r_finger_tip_joint)
    if(NOT err MATCHES "--lock ${j}=")
      list(APPEND failures "pr2_check: ${j} is not in the --lock list: ${err}")
    endif()
  endforeach()
  if(err MATCHES "l_shoulder_pan_joint")
    list(APPEND failures "pr2_check: the left arm, fixed to the base, is asked to be locked: ${err}")
  endif()
  run(pr2_lock_rest ok "note: .*joint[(]s[)] off the chain hang from links fixed to 'torso_lift_link'.*l_shoulder_pan_joint"
      check "${pr2}" --base torso_lift_link --tip r_wrist_roll_link --lock-rest 0)
  expect_out(pr2_lock_rest "pr2: 7 joints, URDF chain")
else()
  message(STATUS "../shared/urdf/corpus not found: the PR2 checks skipped")
endif()

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "command line (URDF, friction):\n  ${text}")
endif()
message(STATUS "command line (URDF, friction): all checks passed")
