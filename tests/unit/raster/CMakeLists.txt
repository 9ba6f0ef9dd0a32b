add_executable(raster_unit_test
  coverage_test.cpp
  fragment_ops_test.cpp
  line_point_test.cpp
  line_walk_test.cpp
  queued_outline_test.cpp
  blend_stencil_test.cpp
  texture_test.cpp
  wide_primitive_test.cpp
  polygon_offset_test.cpp
  line_stipple_test.cpp
  simple_triangle_test.cpp)
target_link_libraries(raster_unit_test PRIVATE swgl_raster GTest::gtest_main)
gtest_discover_tests(raster_unit_test)
