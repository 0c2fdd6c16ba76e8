# The README's and generator/README.md's published numbers, made from the committed docs/ data.
#
# Refresh everything after a run (scripts/run.sh does all three steps and then this one):
#   cmake -P scripts/readme_tables.cmake               # rewrite every marker block in place
#   cmake -DCHECK=ON -P scripts/readme_tables.cmake    # only compare; fail naming table, row, values
# Optional: -DSOURCE=<repository root> (default: the parent of this script's directory).
#
# A block is the text between `<!-- dyngen:table NAME -->` and `<!-- dyngen:end -->`, each on a
# line of its own. Everything inside is produced here from one docs/ file; everything outside is
# prose and is left alone. Sources (all written by a run, then committed):
#   docs/bench-puma600.json   dyngen-bench --out (median ns, ratios, op counts per benchmark)
#   docs/ops-puma600.json     dyngen ops robots/puma600.toml --json
#   docs/firmware-puma600.md  firmware_sizes.md of the firmware test (.text sizes, instructions, worst error)
# CMake, not Python, so that the check runs wherever the project configures (CI needs no more).
# string(JSON) needs CMake 3.19; this project requires 3.25.
cmake_minimum_required(VERSION 3.25)

if(NOT SOURCE)
  get_filename_component(SOURCE "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
set(bench_file "${SOURCE}/docs/bench-puma600.json")
set(ops_file "${SOURCE}/docs/ops-puma600.json")
set(firmware_file "${SOURCE}/docs/firmware-puma600.md")

# ---- numbers as text: CMake's math() has only integers, so decimals are rounded by hand ----

# round_decimal(OUT value decimals): half away from zero; "1514.66" 0 -> "1515", "0.4625" 2 -> "0.46".
function(round_decimal out value decimals)
  if(NOT value MATCHES "^([0-9]+)(\\.([0-9]*))?$")
    message(FATAL_ERROR "readme_tables: not a plain non-negative decimal: '${value}'")
  endif()
  set(int "${CMAKE_MATCH_1}")
  set(frac "${CMAKE_MATCH_3}00000000000000000000")
  math(EXPR keep "${decimals} + 1")
  string(SUBSTRING "${frac}" 0 ${keep} digits)
  # "0.46" becomes "046"; the leading zeros go so that math() sees a plain integer. (Not by a
  # REGEX REPLACE of "^0+([0-9])": CMake applies it again after each match, "^" included, and
  # "0904" became "94", so 0.904 printed as 0.09.)
  string(REGEX REPLACE "^0+" "" scaled "${int}${digits}")
  if(scaled STREQUAL "")
    set(scaled 0)
  endif()
  math(EXPR scaled "(${scaled} + 5) / 10")
  if(decimals EQUAL 0)
    set(${out} "${scaled}" PARENT_SCOPE)
    return()
  endif()
  math(EXPR pad "${decimals} + 1")
  string(LENGTH "${scaled}" len)
  while(len LESS pad)
    set(scaled "0${scaled}")
    math(EXPR len "${len} + 1")
  endwhile()
  math(EXPR split "${len} - ${decimals}")
  string(SUBSTRING "${scaled}" 0 ${split} head)
  string(SUBSTRING "${scaled}" ${split} -1 tail)
  set(${out} "${head}.${tail}" PARENT_SCOPE)
endfunction()

# Known values, every run: a rounding that printed 0.904 as 0.09 went unnoticed into the README.
foreach(case "0.90447334|2|0.90" "0.40600770|2|0.41" "0.05|2|0.05" "0.004|2|0.00" "1.0049|2|1.00" "12.345|1|12.3"
             "99.96|1|100.0" "0|2|0.00" "7|0|7" "0.96|0|1")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 value)
  list(GET case 1 decimals)
  list(GET case 2 want)
  round_decimal(got "${value}" ${decimals})
  if(NOT got STREQUAL want)
    message(FATAL_ERROR "readme_tables: round_decimal(${value}, ${decimals}) gives ${got}, not ${want}")
  endif()
endforeach()

# Times: whole nanoseconds from 100 ns up, one decimal below (the run-to-run spread is ~10%,
# so more digits would claim what the machine cannot repeat).
function(format_ns out value)
  if(value MATCHES "^[0-9][0-9][0-9]")
    round_decimal(r "${value}" 0)
  else()
    round_decimal(r "${value}" 1)
  endif()
  set(${out} "${r}" PARENT_SCOPE)
endfunction()

function(format_ratio out value)
  round_decimal(r "${value}" 2)
  set(${out} "${r}" PARENT_SCOPE)
endfunction()

# ---- docs/bench-puma600.json: one variable per benchmark and field ----
function(load_bench)
  file(READ "${bench_file}" json)
  string(JSON n LENGTH "${json}" results)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON r GET "${json}" results ${i})
    string(JSON name GET "${r}" name)
    string(JSON median GET "${r}" median_ns)
    string(JSON ratio GET "${r}" ratio_to_generated_improved_newton_euler)
    string(JSON in_kind ERROR_VARIABLE none GET "${r}" ratio_in_kind)
    string(JSON paper ERROR_VARIABLE none GET "${r}" paper_ratio)
    string(JSON mul ERROR_VARIABLE none GET "${r}" ops mul)
    string(JSON add ERROR_VARIABLE none GET "${r}" ops add)
    string(JSON anchor_ratio ERROR_VARIABLE none GET "${r}" ratio_to_counterpart)  # anchor rows
    foreach(field median ratio in_kind paper mul add anchor_ratio)
      string(MAKE_C_IDENTIFIER "bench_${name}_${field}" var)  # '/' cannot be in a variable reference
      set(${var} "${${field}}" PARENT_SCOPE)
    endforeach()
  endforeach()
endfunction()

# bench(OUT name field): the field, formatted; an absent benchmark is an error, not an empty cell.
function(bench out name field)
  string(MAKE_C_IDENTIFIER "bench_${name}_${field}" var)
  set(v "${${var}}")
  if(v STREQUAL "" OR v MATCHES "NOTFOUND")
    message(FATAL_ERROR "readme_tables: ${bench_file} has no ${field} for benchmark '${name}'")
  endif()
  if(field STREQUAL "median")
    format_ns(v "${v}")
  elseif(field MATCHES "ratio|in_kind")
    format_ratio(v "${v}")
  elseif(field STREQUAL "paper")  # as printed there: CMake's JSON reads 1.6 as 1.6000000000000001
    string(REGEX REPLACE "^([0-9]+[.][0-9]*[1-9])0000+[0-9]$" "\\1" v "${v}")
  endif()
  set(${out} "${v}" PARENT_SCOPE)
endfunction()

# ---- docs/ops-puma600.json: "mul / add" of a function, generated, interpreted or one step off ----
function(load_ops)
  file(READ "${ops_file}" json)
  string(JSON n LENGTH "${json}" functions)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON f GET "${json}" functions ${i})
    string(JSON name GET "${f}" function)
    foreach(kind generated interpreted)
      foreach(c mul add div)
        string(JSON v GET "${f}" ${kind} ${c})
        set("ops_${name}_${kind}_${c}" "${v}" PARENT_SCOPE)
      endforeach()
    endforeach()
    foreach(step fold trig cse factor group)
      foreach(c mul add)
        string(JSON v GET "${f}" generated_without ${step} ${c})
        set("ops_${name}_no_${step}_${c}" "${v}" PARENT_SCOPE)
      endforeach()
    endforeach()
    string(JSON na ERROR_VARIABLE none LENGTH "${f}" algorithms)
    if(NOT none AND na GREATER 0)
      math(EXPR la "${na} - 1")
      foreach(a RANGE ${la})
        # By position, as kForwardDynamicsAlgorithms (generator/generate.hpp) orders them: the
        # names are sentences, poor keys.
        foreach(c mul add div)
          string(JSON v GET "${f}" algorithms ${a} generated ${c})
          set("ops_${name}_alg${a}_${c}" "${v}" PARENT_SCOPE)
        endforeach()
      endforeach()
    endif()
  endforeach()
endfunction()

# ops(OUT name kind): "mul / add", and ", N div" where the function divides.
function(ops out name kind)
  set(m "${ops_${name}_${kind}_mul}")
  if(m STREQUAL "")
    message(FATAL_ERROR "readme_tables: ${ops_file} has no ${kind} count for '${name}'")
  endif()
  set(v "${m} / ${ops_${name}_${kind}_add}")
  set(d "${ops_${name}_${kind}_div}")
  if(d AND NOT d EQUAL 0)
    string(APPEND v ", ${d} div")
  endif()
  set(${out} "${v}" PARENT_SCOPE)
endfunction()

# ---- docs/firmware-puma600.md: the firmware test's table rows and its comparison line ----
function(load_firmware)
  file(READ "${firmware_file}" text)
  string(REGEX MATCHALL "\n[|] `puma600_[a-z0-9_]+` [|][^\n]*" rows "${text}")
  foreach(row ${rows})
    # | `puma600_fn` | label | bytes | mul | add | div | sin | cos | instructions | builtin bytes |
    #   builtin instructions | largest error | calls |   ("–" in the builtin columns when not built)
    if(row MATCHES "`puma600_([a-z0-9_]+)` [|][^|]*[|] ([0-9]+) [|] ([0-9]+) [|] ([0-9]+) [|] ([0-9]+) [|] ([0-9]+) [|] ([0-9]+) [|] ([0-9]+) [|] [0-9–]+ [|] ([0-9–]+) [|]")
      set("fw_${CMAKE_MATCH_1}"
          "${CMAKE_MATCH_3} / ${CMAKE_MATCH_4} / ${CMAKE_MATCH_5}|${CMAKE_MATCH_6}+${CMAKE_MATCH_7}|${CMAKE_MATCH_2}|${CMAKE_MATCH_8}|${CMAKE_MATCH_9}"
          PARENT_SCOPE)
    endif()
  endforeach()
  # The sentence on issue #14's target, as the test wrote it.
  if(text MATCHES "\n(The joint trigonometry of `puma600_improved_newton_euler_tau_f` [^\n]*)")
    set(fw_builtin_ratio "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(fw_builtin_ratio "" PARENT_SCOPE)
  endif()
  if(NOT text MATCHES "largest error ([0-9.e+-]+) \\(([^)]*)\\), tolerance ([0-9.e+-]+): ok")
    message(FATAL_ERROR "readme_tables: ${firmware_file} has no passing compare_torques line")
  endif()
  set(fw_worst "${CMAKE_MATCH_1}" PARENT_SCOPE)
  set(fw_worst_at "${CMAKE_MATCH_2}" PARENT_SCOPE)
  set(fw_tolerance "${CMAKE_MATCH_3}" PARENT_SCOPE)
endfunction()

function(firmware_row out label fn)
  set(v "${fw_${fn}}")
  if(v STREQUAL "")
    message(FATAL_ERROR "readme_tables: ${firmware_file} has no row for puma600_${fn}")
  endif()
  string(REPLACE "|" " | " v "${v}")
  set(${out} "| ${label} `${fn}` | ${v} |\n" PARENT_SCOPE)
endfunction()

include("${CMAKE_CURRENT_LIST_DIR}/readme_tables_blocks.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/readme_tables_apply.cmake")
