# dyngen_add_robot(TARGET <lib> ROBOT <file>
#                  [FORMULATIONS <name>...] [EXTRAS <name>...] [SCALAR double|float|both] [OPTIONS <arg>...])
#
# Makes the static library <lib> from the functions dyngen generates for <file>, with the
# directory of <name>_dynamics.h as a PUBLIC include directory. The sources are regenerated at
# build time whenever the robot file or dyngen changes. FORMULATIONS defaults to the improved
# Newton-Euler (the cheapest torque function), EXTRAS to the dynamics family (inertia bias
# forward_dynamics derivatives: D, D^-1, h, g, C, forward dynamics and their derivatives; add
# regressor, or give none), SCALAR to both; OPTIONS are passed verbatim to `dyngen generate`
# (e.g. URDF's --base, --tip).
#
# Provenance: dyngen runs in the calling project's PROJECT_SOURCE_DIR and is given the robot
# file relative to it, so the banner's `source` and `regenerate` lines name no absolute path and
# two checkouts of the project generate byte-identical files (the regenerate line is then to be
# run in that directory). PROJECT_SOURCE_DIR rather than CMAKE_SOURCE_DIR: the project that calls
# dyngen_add_robot() gives the same text whether it is built alone or inside a super-project.
# A robot file outside that directory is named with "../"; paths inside OPTIONS reach the banner
# as given.
include_guard(GLOBAL)

function(dyngen_add_robot)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "TARGET;ROBOT;SCALAR" "FORMULATIONS;EXTRAS;OPTIONS")
  set(where "dyngen_add_robot(${arg_TARGET})")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "${where}: unexpected arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "${where}: no value given for ${arg_KEYWORDS_MISSING_VALUES}")
  endif()
  if(NOT arg_TARGET)
    message(FATAL_ERROR "dyngen_add_robot: TARGET <library name> is required")
  endif()
  if(NOT arg_ROBOT)
    message(FATAL_ERROR "${where}: ROBOT <robot file> is required")
  endif()
  get_filename_component(robot "${arg_ROBOT}" ABSOLUTE)  # relative to the calling CMakeLists.txt
  if(NOT EXISTS "${robot}" OR IS_DIRECTORY "${robot}")
    message(FATAL_ERROR "${where}: robot file ${robot} not found")
  endif()
  if(NOT DEFINED arg_SCALAR)
    set(arg_SCALAR both)
  elseif(NOT arg_SCALAR MATCHES "^(double|float|both)$")
    message(FATAL_ERROR "${where}: SCALAR must be double, float or both, not '${arg_SCALAR}'")
  endif()
  if(NOT TARGET dyngen::dyngen)
    message(FATAL_ERROR "${where}: no dyngen::dyngen; call find_package(dyngen REQUIRED) first")
  endif()

  if(NOT arg_FORMULATIONS)
    set(arg_FORMULATIONS improved_newton_euler)
  endif()
  if(NOT arg_EXTRAS)
    set(arg_EXTRAS inertia bias forward_dynamics derivatives)
  endif()
  set(args ${arg_OPTIONS} --scalar ${arg_SCALAR})
  foreach(f IN LISTS arg_FORMULATIONS)
    list(APPEND args --formulation ${f})
  endforeach()
  foreach(e IN LISTS arg_EXTRAS)
    list(APPEND args --extra ${e})
  endforeach()

  # The file names depend on the robot's name inside the file: ask dyngen now, and configure
  # again whenever the robot file changes.
  get_target_property(dyngen dyngen::dyngen LOCATION)
  execute_process(COMMAND "${dyngen}" generate "${robot}" ${args} --list-outputs --quiet
                  OUTPUT_VARIABLE names ERROR_VARIABLE error RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    list(JOIN args " " text)
    message(FATAL_ERROR "${where}: dyngen generate ${robot} ${text} --list-outputs failed (${rc}):\n${error}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${robot}")

  set(out "${CMAKE_CURRENT_BINARY_DIR}/${arg_TARGET}_generated")
  string(REPLACE "\n" ";" names "${names}")
  list(TRANSFORM names PREPEND "${out}/" OUTPUT_VARIABLE outputs)
  file(GLOB stale "${out}/*")  # another robot name's files, which would shadow the new ones
  list(REMOVE_ITEM stale ${outputs})
  if(stale)
    file(REMOVE ${stale})
  endif()
  file(MAKE_DIRECTORY "${out}")
  file(RELATIVE_PATH source "${PROJECT_SOURCE_DIR}" "${robot}")  # for the banner (above)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND dyngen::dyngen generate "${source}" --out "${out}" ${args} --quiet
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    DEPENDS "${robot}" dyngen::dyngen
    COMMENT "dyngen: generating ${arg_TARGET} from ${robot}"
    VERBATIM)
  add_library(${arg_TARGET} STATIC ${outputs})
  set_target_properties(${arg_TARGET} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_include_directories(${arg_TARGET} PUBLIC "${out}")
endfunction()
