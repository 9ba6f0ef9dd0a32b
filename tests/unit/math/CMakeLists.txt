# unit tests for src/math
add_executable(math_unit_test mat4_test.cpp)
target_link_libraries(math_unit_test PRIVATE swgl_math GTest::gtest_main)
gtest_discover_tests(math_unit_test)
