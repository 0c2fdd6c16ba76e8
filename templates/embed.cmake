# Writes the template files into a C++ header of string constants, so that the dyngen binary
# needs no files beside it. Usage: cmake -DOUT=templates.hpp -DIN="a.in;b.in" -P embed.cmake
set(text "// Generated from templates/ by templates/embed.cmake. Do not edit.\n#pragma once\nnamespace dyngen::gen::templates {\n")
foreach(file ${IN})
  file(READ "${file}" content)
  # A header that the generated code shares (runtime/include/dyngen/sincos.hpp): only the text
  # between its marker lines, so that the header and the generated files hold the same code.
  string(FIND "${content}" "// ---- dyngen sincos kernel begin ----" begin)
  if(begin GREATER -1)
    string(FIND "${content}" "// ---- dyngen sincos kernel end ----" end)
    math(EXPR length "${end} - ${begin}")
    string(SUBSTRING "${content}" ${begin} ${length} content)
  endif()
  get_filename_component(stem "${file}" NAME_WE)
  string(APPEND text "inline constexpr const char* ${stem} = R\"dyngen_template(${content})dyngen_template\";\n")
endforeach()
string(APPEND text "}  // namespace dyngen::gen::templates\n")
file(WRITE "${OUT}.tmp" "${text}")
file(RENAME "${OUT}.tmp" "${OUT}")
