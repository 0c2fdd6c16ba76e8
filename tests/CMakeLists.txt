find_package(GTest REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(dyngen_tests
  test_robot_file.cpp
  test_agreement.cpp
  test_oracle_kdl.cpp
  test_physics.cpp
)
target_compile_options(dyngen_tests PRIVATE -Wall -Wextra)
target_compile_definitions(dyngen_tests PRIVATE
  DYNGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DYNGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(dyngen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(dyngen_tests PRIVATE dyngen::runtime GTest::gtest_main ${orocos_kdl_LIBRARIES})
include(GoogleTest)
gtest_discover_tests(dyngen_tests DISCOVERY_TIMEOUT 60)
