# Stress tests across modules.

# One thread or several must give the same pixels (src/raster/parallel_raster.h).
add_test(NAME stress.threads_identical
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:swgl_bench> -DLIB_DIR=${SWGL_LIB_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/threads -P ${CMAKE_CURRENT_SOURCE_DIR}/threads_identical.cmake)
