# unit tests for src/geometry. The clipper and viewport sources are compiled in directly so these tests
# depend only on swgl_math (and the raster header), not on the rest of swgl_geometry.
add_executable(geometry_unit_test clip_test.cpp viewport_test.cpp
  ${CMAKE_SOURCE_DIR}/src/geometry/clip.cpp ${CMAKE_SOURCE_DIR}/src/geometry/viewport.cpp)
target_link_libraries(geometry_unit_test PRIVATE swgl_math GTest::gtest_main)
gtest_discover_tests(geometry_unit_test)

# The vertex stage's reference accuracy mode against the plain double reference (tests/reference).
add_executable(geometry_reference_test reference_arithmetic_test.cpp)
target_link_libraries(geometry_reference_test PRIVATE swgl_geometry swgl_lighting_reference GTest::gtest_main)
gtest_discover_tests(geometry_reference_test)
