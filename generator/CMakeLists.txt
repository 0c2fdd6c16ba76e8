# The dyngen command line: check, eval, generate. The symbolic part (GiNaC) lives only here.
find_package(OpenSSL REQUIRED)

set(template_files
  ${PROJECT_SOURCE_DIR}/templates/header.h.in
  ${PROJECT_SOURCE_DIR}/templates/source.cpp.in
  ${PROJECT_SOURCE_DIR}/templates/function.in
  ${PROJECT_SOURCE_DIR}/runtime/include/dyngen/sincos.hpp)  # the --trig builtin kernel
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/templates.hpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/templates.hpp "-DIN=${template_files}"
          -P ${PROJECT_SOURCE_DIR}/templates/embed.cmake
  DEPENDS ${template_files} ${PROJECT_SOURCE_DIR}/templates/embed.cmake
  COMMENT "Embedding templates/"
  VERBATIM)

add_library(dyngen_symbolic STATIC symbolic.cpp normal_form.cpp ops.cpp program.cpp renormalize.cpp schedule.cpp emit.cpp emit_batch.cpp exact_base_parameters.cpp
  record.cpp functions.cpp regressor_functions.cpp units.cpp model_checks.cpp policy_search.cpp provenance.cpp
  atomic_write.cpp generate.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/templates.hpp)
target_include_directories(dyngen_symbolic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# -O2 in Release, not CMake's -O3: the generator spends its time in GiNaC, not in its own code,
# and -O3 only made its template-heavy files (the formulations on Sym, double and binary128)
# slower to compile, 10 to 25% of the build's longest units.
set(generator_optimization $<$<CONFIG:Release>:-O2>)
target_compile_options(dyngen_symbolic PRIVATE -Wall -Wextra -Wpedantic ${generator_optimization})
target_compile_definitions(dyngen_symbolic PRIVATE DYNGEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(dyngen_symbolic PUBLIC dyngen::runtime PkgConfig::GINAC fmt::fmt PRIVATE OpenSSL::Crypto)

add_executable(dyngen main.cpp cli_robot.cpp cli_report.cpp cli_eval.cpp cli_generate.cpp cli_ops.cpp cli_ops_parallel.cpp cli_simulate.cpp cli_identify.cpp)
target_compile_options(dyngen PRIVATE -Wall -Wextra -Wpedantic ${generator_optimization})
target_link_libraries(dyngen PRIVATE dyngen_symbolic dyngen::urdf CLI11::CLI11 fmt::fmt quadmath)
install(TARGETS dyngen EXPORT dyngenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
