# The dyngen command line: check, eval (and, with the generator, generate and ops).
add_executable(dyngen main.cpp cli_eval.cpp)
target_compile_options(dyngen PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(dyngen PRIVATE dyngen::runtime CLI11::CLI11 fmt::fmt)
