# Stress tests across modules.

# One thread or several must give the same pixels (src/raster/parallel_raster.h).
add_test(NAME stress.threads_identical
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:swgl_bench> -DLIB_DIR=${SWGL_LIB_DIR}
          -DVARIABLE=SWGL_THREADS "-DVALUES=1;3"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/threads -P ${CMAKE_CURRENT_SOURCE_DIR}/renders_identical.cmake)

# The SSE2 and the AVX2 span paths must give the same pixels (src/raster/simple_span.h). On a CPU
# without AVX2 both renders take the SSE2 path and the test checks nothing more than determinism.
add_test(NAME stress.simd_identical
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:swgl_bench> -DLIB_DIR=${SWGL_LIB_DIR}
          -DVARIABLE=SWGL_SIMD "-DVALUES=sse2;avx2;auto"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/simd -P ${CMAKE_CURRENT_SOURCE_DIR}/renders_identical.cmake)

# The demo scenes for 10,000 frames with contexts, lists and textures churned: flat peak memory, no
# descriptor or thread left behind (soak_test.cpp).
add_executable(soak_test soak_test.cpp)
target_include_directories(soak_test PRIVATE ${CMAKE_SOURCE_DIR}/demos)
target_link_libraries(soak_test PRIVATE swgl_demo_scenes GTest::gtest_main)
gtest_discover_tests(soak_test PROPERTIES LABELS stress TIMEOUT 300)
