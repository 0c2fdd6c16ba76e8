# The content of each marker block (included by readme_tables.cmake). block_<NAME>(OUT) sets OUT
# to the block's full text, header included, so that the table's shape lives here and its
# numbers in docs/; the row labels are prose and stay with the table.

# README: the torque function and its variants, with the references they are measured against.
function(block_bench-torque out)
  set(t "| | ns/call | vs. generated improved N-E |\n|---|--:|--:|\n")
  foreach(row
      "generated improved N-E, `puma600_improved_newton_euler_tau`|generated/improved_newton_euler"
      "… with precomputed sin/cos, `_tau_sc`|generated_sc/improved_newton_euler"
      "… in float, `_tau_f`|float/improved_newton_euler"
      "… with the parameters an argument, `_tau_p`|generated/improved_newton_euler_p"
      "interpreted improved N-E (the template on `double`)|interpreted/improved_newton_euler"
      "Orocos KDL `ChainIdSolver_RNE`|kdl/ChainIdSolver_RNE"
      "six `sin` + six `cos` alone|trig/6_sin_6_cos"
      "generated regressor Y, 6 × 84|generated/regressor"
      "interpreted regressor Y|interpreted/regressor"
      "generated base regressor Y_B, 6 × 58|generated/base_regressor")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 name)
    bench(ns "${name}" median)
    bench(ratio "${name}" ratio)
    string(APPEND t "| ${label} | ${ns} | ${ratio} |\n")
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: the improved N-E tau one state per call and in batches of 256 (ns per state), by
# compiler flags, trigonometry and scalar: dyngen-bench's trig_* and native_* rows, one run.
function(block_bench-batch out)
  set(t "| code | one call, ns | batch of 256, ns per state |\n|---|--:|--:|\n")
  foreach(flags "-O2|trig" "-O3 -march=native|native")
    string(REPLACE "|" ";" flags "${flags}")
    list(GET flags 0 label)
    list(GET flags 1 prefix)
    foreach(trig libm builtin)
      foreach(scalar "double|" "float|_float")
        string(REPLACE "|" ";" scalar "${scalar}")
        list(GET scalar 0 type)
        list(GET scalar 1 suffix)
        bench(single "${prefix}_${trig}${suffix}/improved_newton_euler" median)
        bench(batch "${prefix}_${trig}${suffix}_batch/improved_newton_euler" median)
        string(APPEND t "| ${label}, ${trig} trig, ${type} | ${single} | ${batch} |\n")
      endforeach()
    endforeach()
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: Pinocchio + CppADCodeGen's code for the same arm (issue #14's anchor) beside dyngen's,
# each pair built with the same flags in one run (runtime/bench/anchor.cpp). A run without the
# anchor's files has no such rows, and the block says so instead.
function(block_bench-anchor out)
  if(NOT DEFINED bench_anchor_rnea_median)
    set(${out} "No anchor in this run: dyngen-bench times Pinocchio + CppADCodeGen's code when \
`DYNGEN_ANCHOR_DIR` (default `../shared/anchors/cppadcodegen-puma600`) holds it.\n" PARENT_SCOPE)
    return()
  endif()
  string(CONCAT t "| function | dyngen -O2, ns | theirs -O2, ns | theirs / ours | dyngen -O3 -march=native, ns "
                  "| theirs, ns | theirs / ours |\n|---|--:|--:|--:|--:|--:|--:|\n")
  foreach(row
      "τ (their RNEA)|rnea|improved_newton_euler"
      "D(q) (CRBA, upper triangle)|crba|inertia_matrix"
      "D(q)⁻¹ (upper triangle)|minv|inverse_inertia_matrix"
      "forward dynamics (ABA)|aba|forward_dynamics"
      "∂τ/∂q, ∂τ/∂q̇ (theirs with ∂τ/∂q̈ = D)|drnea|inverse_dynamics_derivatives"
      "∂q̈/∂(q, q̇, τ)|daba|forward_dynamics_derivatives")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 theirs)
    list(GET row 2 fn)
    bench(o "generated/${fn}" median)
    bench(a "anchor/${theirs}" median)
    bench(ar "anchor/${theirs}" anchor_ratio)
    bench(n "native_builtin/${fn}" median)
    bench(an "anchor_native/${theirs}" median)
    bench(anr "anchor_native/${theirs}" anchor_ratio)
    string(APPEND t "| ${label} | ${o} | ${a} | ${ar} | ${n} | ${an} | ${anr} |\n")
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: the dynamics family, generated beside interpreted and KDL.
function(block_bench-family out)
  string(CONCAT t "| function | generated -O2, ns | vs. τ -O2 | generated -O3 -march=native, ns | vs. τ native "
                  "| interpreted ns | KDL ns |\n|---|--:|--:|--:|--:|--:|--:|\n")
  set(native inertia_matrix inverse_inertia_matrix coriolis_centrifugal gravity coriolis_matrix forward_dynamics
             inverse_dynamics_derivatives forward_dynamics_derivatives)  # family_native.cpp
  foreach(row
      "D(q) `inertia_matrix`|inertia_matrix|ChainDynParam_JntToMass"
      "D(q)⁻¹ `inverse_inertia_matrix`|inverse_inertia_matrix|"
      "h(q, q̇) `coriolis_centrifugal`|coriolis_centrifugal|ChainDynParam_JntToCoriolis"
      "g(q) `gravity`|gravity|ChainDynParam_JntToGravity"
      "C(q, q̇) `coriolis_matrix`|coriolis_matrix|"
      "forward dynamics `forward_dynamics`|forward_dynamics|ChainFdSolver_RNE"
      "… with the parameters an argument, `forward_dynamics_p`|forward_dynamics_p|"
      "∂τ/∂q, ∂τ/∂q̇ `inverse_dynamics_derivatives`|inverse_dynamics_derivatives|"
      "∂q̈/∂(q, q̇, τ) `forward_dynamics_derivatives`|forward_dynamics_derivatives|"
      "the paper's L-E D, `lagrange_euler_inertia_matrix`|lagrange_euler_inertia_matrix|"
      "the paper's L-E h, `lagrange_euler_coriolis_centrifugal`|lagrange_euler_coriolis_centrifugal|")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 fn)
    list(GET row 2 kdl)
    bench(ns "generated/${fn}" median)
    bench(ratio "generated/${fn}" ratio)
    if(fn STREQUAL "forward_dynamics_p")  # the interpreted code always takes its parameters
      bench(ins "interpreted/forward_dynamics" median)
    else()
      bench(ins "interpreted/${fn}" median)
    endif()
    set(nns "–")
    set(nratio "–")
    if(fn IN_LIST native)  # over native_builtin/improved_newton_euler, tau built the same way
      bench(nns "native_builtin/${fn}" median)
      bench(nratio "native_builtin/${fn}" in_kind)
    endif()
    set(k "–")
    if(kdl)
      bench(k "kdl/${kdl}" median)
      string(REGEX REPLACE "^ChainDynParam_" "" shown "${kdl}")
      set(k "${k} (`${shown}`)")
    endif()
    string(APPEND t "| ${label} | ${ns} | ${ratio} | ${nns} | ${nratio} | ${ins} | ${k} |\n")
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: the paper's Table-2 beside the same ratios here (ratio to the improved N-E of one kind).
function(block_table2 out)
  string(CONCAT t "| formulation | paper | interpreted | generated | mul / add interpreted | mul / add generated |\n"
                  "|---|--:|--:|--:|--:|--:|\n")
  foreach(row "Lagrange–Euler|lagrange_euler" "recursive L-E 4×4|recursive_lagrange"
              "recursive L-E 3×3|recursive_lagrange_3x3" "N-E, base coordinates|newton_euler"
              "improved N-E|improved_newton_euler")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 f)
    bench(paper "generated/${f}" paper)
    bench(ri "interpreted/${f}" in_kind)
    bench(rg "generated/${f}" in_kind)
    bench(im "interpreted/${f}" mul)
    bench(ia "interpreted/${f}" add)
    bench(gm "generated/${f}" mul)
    bench(ga "generated/${f}" add)
    string(APPEND t "| ${label} | ${paper} | ${ri} | ${rg} | ${im} / ${ia} | ${gm} / ${ga} |\n")
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: the float twins on the Cortex-M4F, from the firmware test's own table.
function(block_firmware-sizes out)
  set(t "| function | mul / add / div | sin+cos | Cortex-M4F `.text`, bytes | instructions per call, libm trig | … builtin trig |\n|---|--:|--:|--:|--:|--:|\n")
  foreach(row
      "Lagrange–Euler|lagrange_euler_tau_f" "recursive L-E 4×4|recursive_lagrange_tau_f"
      "recursive L-E 3×3|recursive_lagrange_3x3_tau_f" "N-E, base coordinates|newton_euler_tau_f"
      "improved N-E|improved_newton_euler_tau_f" "improved N-E, sin/cos given,|improved_newton_euler_tau_sc_f"
      "improved N-E, π given,|improved_newton_euler_tau_p_f" "D(q), composite rigid body,|inertia_matrix_f"
      "D(q)⁻¹|inverse_inertia_matrix_f" "h(q, q̇)|coriolis_centrifugal_f" "g(q)|gravity_f"
      "C(q, q̇)|coriolis_matrix_f" "forward dynamics|forward_dynamics_f"
      "forward dynamics, π given,|forward_dynamics_p_f"
      "∂τ/∂(q, q̇)|inverse_dynamics_derivatives_f" "∂q̈/∂(q, q̇, τ)|forward_dynamics_derivatives_f"
      "regressor Y, 6×84,|regressor_f" "base regressor Y_B, 6×58,|base_regressor_f"
      "D(q) from L-E,|lagrange_euler_inertia_matrix_f" "h(q, q̇) from L-E,|lagrange_euler_coriolis_centrifugal_f"
      "C(q, q̇) from L-E,|lagrange_euler_coriolis_matrix_f" "G(q) from L-E,|lagrange_euler_gravity_f")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 fn)
    firmware_row(line "${label}" "${fn}")
    string(APPEND t "${line}")
  endforeach()
  if(fw_builtin_ratio)
    string(APPEND t "\n${fw_builtin_ratio}\n")
  endif()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# README: one sentence, the worst float-vs-double error the firmware test printed.
function(block_firmware-accuracy out)
  set(${out} "Measured by the firmware test (`docs/firmware-puma600.md`): the largest error over all \
outputs and states is ${fw_worst} (${fw_worst_at}), relative to that output's full scale over the \
states as `firmware/compare.cpp` defines it; the test allows ${fw_tolerance} there (each function's \
error and tolerance: `docs/firmware-puma600.md`).\n" PARENT_SCOPE)
endfunction()

# generator/README.md: each simplification step switched off in turn.
function(block_ops-steps out)
  set(t "| function | all steps | no fold | no trig | no cse | no factor | no group |\n|---|--:|--:|--:|--:|--:|--:|\n")
  foreach(row
      "improved N-E τ|improved_newton_euler_tau" "N-E in base coordinates τ|newton_euler_tau"
      "recursive L-E 3×3 τ|recursive_lagrange_3x3_tau" "recursive L-E 4×4 τ|recursive_lagrange_tau"
      "Lagrange–Euler τ|lagrange_euler_tau" "D(q), L-E|lagrange_euler_inertia_matrix"
      "h(q, q̇), L-E|lagrange_euler_coriolis_centrifugal" "C(q, q̇), L-E|lagrange_euler_coriolis_matrix"
      "G(q), L-E|lagrange_euler_gravity")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 fn)
    ops(all "${fn}" generated)
    string(APPEND t "| ${label} | ${all}")
    foreach(step fold trig cse factor group)
      ops(c "${fn}" no_${step})
      string(APPEND t " | ${c}")
    endforeach()
    string(APPEND t " |\n")
  endforeach()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# generator/README.md: what folding and CSE are worth, as ranges over the functions of
# ops-steps (per cent of the multiplications folding removes; no-cse over all-steps multiplications).
function(block_ops-worth out)
  set(fold_lo 101)
  set(fold_hi -1)
  foreach(fn improved_newton_euler_tau newton_euler_tau recursive_lagrange_3x3_tau recursive_lagrange_tau
             lagrange_euler_tau lagrange_euler_inertia_matrix lagrange_euler_coriolis_centrifugal
             lagrange_euler_coriolis_matrix lagrange_euler_gravity)
    set(g "${ops_${fn}_generated_mul}")
    set(nf "${ops_${fn}_no_fold_mul}")
    if(g STREQUAL "" OR nf STREQUAL "")
      message(FATAL_ERROR "readme_tables: ${ops_file} has no counts for '${fn}'")
    endif()
    math(EXPR pct "(100 * (${nf} - ${g}) + ${nf} / 2) / ${nf}")  # rounded to the nearest per cent
    if(pct LESS fold_lo)
      set(fold_lo ${pct})
    endif()
    if(pct GREATER fold_hi)
      set(fold_hi ${pct})
    endif()
  endforeach()
  set(g "${ops_lagrange_euler_tau_generated_mul}")
  set(nc "${ops_lagrange_euler_tau_no_cse_mul}")
  math(EXPR x100 "(100 * ${nc} + ${g} / 2) / ${g}")
  math(EXPR xi "${x100} / 100")
  math(EXPR xf "${x100} % 100")
  if(xf LESS 10)
    set(xf "0${xf}")
  endif()
  set(${out} "Measured by `dyngen ops robots/puma600.toml --json` (`docs/ops-puma600.json`), over the \
nine functions of the table above: folding removes ${fold_lo}% to ${fold_hi}% of the multiplications \
(by function); without CSE, Lagrange–Euler's τ needs ${xi}.${xf}× the multiplications.\n" PARENT_SCOPE)
endfunction()

# README: the dynamics family's op counts beside issue #11's goals (the goals are prose, kept
# here with the table; the counts come from docs/), and which goals the counts miss.
function(block_ops-family out)
  string(CONCAT t "| function | algorithm (file in `runtime/include/dyngen/`) | PUMA-600 generated mul / add "
                  "| goal (issue #11) | Lagrange–Euler's |\n|---|---|--:|--:|--:|\n")
  ops(fd0 forward_dynamics alg0)
  ops(fd1 forward_dynamics alg1)
  set(missed "")
  foreach(row
      "D(q)|composite rigid body, Walker & Orin method 3, link frames (`composite_rigid_body.hpp`)|inertia_matrix|200|lagrange_euler_inertia_matrix"
      "D⁻¹(q)|the same D, L diag(d) Lᵀ, L⁻ᵀ diag(1/d) L⁻¹ (`inverse_inertia_matrix.hpp`, `ldlt.hpp`)|inverse_inertia_matrix|400|"
      "h(q, q̇)|improved N-E at q̈ = 0, no gravity (`bias_forces.hpp`)|coriolis_centrifugal|200|lagrange_euler_coriolis_centrifugal"
      "g(q)|improved N-E at rest (`bias_forces.hpp`)|gravity||lagrange_euler_gravity"
      "C(q, q̇)|½ ∂h/∂q̇ of the improved N-E of the arm at half its inertial parameters, the cheaper of dual numbers and the analytical derivatives (`inverse_dynamics_derivatives.hpp`, `rnea_derivatives.hpp`)|coriolis_matrix|500|lagrange_euler_coriolis_matrix"
      "forward dynamics|cheaper of CRBA + LDLᵀ (${fd0}) and the articulated-body algorithm (${fd1}) (`forward_dynamics.hpp`, `articulated_body.hpp`)|forward_dynamics|500|"
      "∂τ/∂q, ∂τ/∂q̇|cheaper of the improved N-E on dual numbers, once per joint and direction, and its analytical derivatives in link frames, Carpentier & Mansard 2018 (`inverse_dynamics_derivatives.hpp`, `rnea_derivatives.hpp`, `dyngen ops` prints both)|inverse_dynamics_derivatives|1200|"
      "∂q̈/∂(q, q̇, τ)|−D⁻¹ ∂τ/∂(q, q̇) at q̈ = FD, and D⁻¹ (`forward_dynamics_derivatives.hpp`)|forward_dynamics_derivatives|1700|")
    string(REPLACE "|" ";" row "${row}")
    list(GET row 0 label)
    list(GET row 1 algorithm)
    list(GET row 2 fn)
    list(GET row 3 goal)
    list(GET row 4 le)
    ops(g "${fn}" generated)
    set(l "–")
    if(le)
      ops(l "${le}" generated)
    endif()
    set(goal_cell "–")
    if(goal)
      set(goal_cell "≤ ${goal}")
      if(ops_${fn}_generated_mul GREATER goal)
        list(APPEND missed "${label} (${ops_${fn}_generated_mul}, goal ${goal})")
      endif()
    endif()
    string(APPEND t "| ${label} | ${algorithm} | ${g} | ${goal_cell} | ${l} |\n")
  endforeach()
  if(missed)
    list(JOIN missed ", " missed)
    string(APPEND t "\nIn these counts, issue #11's multiplication goals not reached: ${missed}.\n")
  else()
    string(APPEND t "\nIn these counts, every multiplication goal of issue #11 is reached.\n")
  endif()
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

# Which docs/ file each block needs, so that a README holding only some blocks needs only those.
set(block_source_bench-torque bench)
set(block_source_bench-family bench)
set(block_source_bench-batch bench)
set(block_source_bench-anchor bench)
set(block_source_table2 bench)
set(block_source_firmware-sizes firmware)
set(block_source_firmware-accuracy firmware)
set(block_source_ops-steps ops)
set(block_source_ops-worth ops)
set(block_source_ops-family ops)
