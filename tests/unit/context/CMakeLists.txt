# unit tests for src/context
add_executable(context_unit_test framebuffer_test.cpp)
target_link_libraries(context_unit_test PRIVATE swgl_context GTest::gtest_main)
gtest_discover_tests(context_unit_test)
