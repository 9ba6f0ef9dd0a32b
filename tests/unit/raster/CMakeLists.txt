add_executable(raster_unit_test
  coverage_test.cpp
  fragment_ops_test.cpp
  line_point_test.cpp
  line_walk_test.cpp
  queued_outline_test.cpp
  queued_shared_test.cpp
  line_quad_lanes_test.cpp
  blend_stencil_test.cpp
  texture_test.cpp
  texture_lod_test.cpp
  worker_pool_test.cpp
  wide_primitive_test.cpp
  polygon_offset_test.cpp
  line_stipple_test.cpp
  simple_triangle_test.cpp)
target_link_libraries(raster_unit_test PRIVATE swgl_raster GTest::gtest_main)
gtest_discover_tests(raster_unit_test)
# The line walk once more on the scalar path (the default takes the eight-wide one where the CPU has
# AVX2): both must draw exactly the covered pixels and writeFragment's bytes.
gtest_discover_tests(raster_unit_test TEST_PREFIX "sse2." TEST_FILTER "LineWalk.*"
                     PROPERTIES ENVIRONMENT "SWGL_SIMD=sse2")
