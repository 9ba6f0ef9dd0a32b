# tests that go through the exported C API of the built libraries

# Every test below carries the label `api` (ctest -L api; tools/sanitize.sh runs unit and api).
set_property(DIRECTORY PROPERTY LABELS api)

# Export coverage: dlopen()s the built sonames, so it must run after they are linked.
add_executable(api_exports_test api_exports_test.cpp)
target_include_directories(api_exports_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(api_exports_test PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}")
target_link_libraries(api_exports_test PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
add_dependencies(api_exports_test swgl swgl_libGL swgl_libOpenGL swgl_libOSMesa)
gtest_discover_tests(api_exports_test)

# The generated proc table and stubs on their own, from source (see the test's comment for why).
add_executable(proc_table_test proc_table_test.cpp
  ${CMAKE_SOURCE_DIR}/src/api/proc_table.cpp
  ${CMAKE_SOURCE_DIR}/src/api/unimplemented.cpp
  ${CMAKE_SOURCE_DIR}/src/api/generated/gl_proc_table.cpp
  ${CMAKE_SOURCE_DIR}/src/api/generated/gl_stubs.cpp)
target_include_directories(proc_table_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(proc_table_test PRIVATE GTest::gtest_main)
gtest_discover_tests(proc_table_test)

# The committed generated files must match what tools/gen_gl.py makes from the registry today.
add_test(NAME generated_files_up_to_date
  COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tools/gen_gl.py
          --registry ${SWGL_REGISTRY_DIR} --out ${CMAKE_SOURCE_DIR} --check)

# Vertex arrays (GL 1.5 section 2.8) through the exported API, each test on its own OSMesa context.
add_executable(arrays_api_test arrays_test.cpp)
target_link_libraries(arrays_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(arrays_api_test)

# Buffer objects (GL 1.5 section 2.9) and arrays read through them.
add_executable(buffer_object_api_test buffer_object_test.cpp)
target_link_libraries(buffer_object_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(buffer_object_api_test)

# State queries, errors, glReadPixels and queued drawing through libswgl, one OSMesa context per test.
find_package(Threads REQUIRED)
foreach(get_test state_test errors_test readpixels_test queued_drawing_test
                 accuracy_hints_test)
  add_executable(${get_test} ${get_test}.cpp)
  target_link_libraries(${get_test} PRIVATE swgl GTest::gtest_main Threads::Threads)
  gtest_discover_tests(${get_test})
endforeach()

# Texture objects, images, parameters and environment through the exported API (GL 1.5 section 3.8).
add_executable(texture_api_test texture_api_test.cpp)
target_link_libraries(texture_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(texture_api_test)

# The OSMesa API itself, against Mesa 22's measured behaviour.
add_executable(osmesa_api_test osmesa_test.cpp)
target_link_libraries(osmesa_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(osmesa_api_test)

# glPushAttrib / glPopAttrib and the client pair (GL 1.5 section 6.1.14).
add_executable(attrib_api_test attrib_test.cpp)
target_link_libraries(attrib_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(attrib_api_test)

# Raster position, glBitmap, glDrawPixels, glCopyPixels, zoom and pixel transfer (GL 1.5 2.13, 3.6-3.7, 4.3.3).
add_executable(pixel_rect_test pixel_rect_test.cpp)
target_link_libraries(pixel_rect_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(pixel_rect_test)

# GLU (Debian's libGLU links libOpenGL.so.0) reaching our context; LD_LIBRARY_PATH puts our sonames first.
find_library(SWGL_GLU_LIBRARY NAMES GLU)
if(SWGL_GLU_LIBRARY)
  add_executable(glu_api_test glu_test.cpp)
  target_link_libraries(glu_api_test PRIVATE swgl ${SWGL_GLU_LIBRARY} GTest::gtest_main)
  target_compile_definitions(glu_api_test PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}")
  add_dependencies(glu_api_test swgl_libOpenGL)
  gtest_discover_tests(glu_api_test PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${SWGL_LIB_DIR}")
endif()

# Evaluators: glMap, glGetMap, grids, GL_EVAL_BIT, display lists and evaluated vertices (GL 1.5 section 5.1).
add_executable(evaluator_api_test evaluator_test.cpp)
target_link_libraries(evaluator_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(evaluator_api_test)

# glPixelMap, glGetPixelMap and the pixel-transfer table lookups (GL 1.5 sections 3.6.3-3.6.5).
add_executable(pixel_map_test pixel_map_test.cpp)
target_link_libraries(pixel_map_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(pixel_map_test)

# Texture coordinate generation (GL 1.5 section 2.11.4) through the exported API.
add_executable(texgen_api_test texgen_test.cpp)
target_link_libraries(texgen_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(texgen_api_test)

# glCopyTexImage2D, glCopyTexSubImage2D and glGetTexImage (GL 1.5 sections 3.8.2, 6.1.4).
add_executable(copy_texture_test copy_texture_test.cpp)
target_link_libraries(copy_texture_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(copy_texture_test)

# glDrawBuffer / glReadBuffer (GL 1.5 sections 4.2.1, 4.3.2) on OSMesa.
add_executable(color_buffer_select_test color_buffer_select_test.cpp)
target_link_libraries(color_buffer_select_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(color_buffer_select_test)

# glPolygonStipple / glGetPolygonStipple and the stipple's effect (GL 1.5 section 3.5.2).
add_executable(polygon_stipple_test polygon_stipple_test.cpp)
target_link_libraries(polygon_stipple_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(polygon_stipple_test)

# GL 1.4 secondary colour, GL_COLOR_SUM and fog coordinates (GL 1.5 sections 2.7, 2.8, 3.9, 3.10).
add_executable(secondary_color_test secondary_color_test.cpp)
target_link_libraries(secondary_color_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(secondary_color_test)

add_executable(texture_combine_test texture_combine_test.cpp)
target_link_libraries(texture_combine_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(texture_combine_test)

add_executable(blend_test blend_test.cpp)
target_link_libraries(blend_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(blend_test)

add_executable(transpose_multidraw_test transpose_multidraw_test.cpp)
target_link_libraries(transpose_multidraw_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(transpose_multidraw_test)

# Selection and feedback against Mesa's libOSMesa.so.8 in the same process (both dlopened, with
# RTLD_DEEPBIND, which the sanitizer runtimes refuse: like the conformance scenes, which also run Mesa,
# it is left out of a SWGL_SANITIZE build).
find_file(SWGL_MESA_OSMESA libOSMesa.so.8 PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
if(SWGL_MESA_OSMESA AND NOT SWGL_SANITIZE)
  add_executable(select_feedback_mesa_test select_feedback_mesa_test.cpp)
  target_compile_definitions(select_feedback_mesa_test PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}"
                             SWGL_MESA_OSMESA="${SWGL_MESA_OSMESA}")
  target_link_libraries(select_feedback_mesa_test PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(select_feedback_mesa_test swgl swgl_libOSMesa)
  gtest_discover_tests(select_feedback_mesa_test)
endif()

# Picking through GLU's gluPickMatrix and GL_SELECT, hit records as Mesa gives them.
if(SWGL_GLU_LIBRARY)
  add_executable(pick_test pick_test.cpp)
  target_link_libraries(pick_test PRIVATE swgl ${SWGL_GLU_LIBRARY} GTest::gtest_main)
  add_dependencies(pick_test swgl_libOpenGL)
  gtest_discover_tests(pick_test PROPERTIES ENVIRONMENT "LD_LIBRARY_PATH=${SWGL_LIB_DIR}")
endif()

# A glBegin/glEnd longer than a block, drawn a block at a time, against one batch of the same vertices,
# and the peak memory of a 5M-point glBegin/glEnd.
add_executable(streamed_begin_end_test streamed_begin_end_test.cpp)
target_link_libraries(streamed_begin_end_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(streamed_begin_end_test PROPERTIES LABELS api)

# The accumulation buffer (GL 1.5 section 4.2.4) against Mesa 22's measured values.
add_executable(accum_api_test accum_test.cpp)
target_link_libraries(accum_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(accum_api_test)

# GL 1.4 point parameters (GL 1.5 section 3.3) against Mesa 22's measured values.
add_executable(point_parameter_api_test point_parameter_test.cpp)
target_link_libraries(point_parameter_api_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(point_parameter_api_test)

# Out of memory (GL 1.5 section 2.5): GL_OUT_OF_MEMORY under an address-space limit, each case in a
# child process; skipped under sanitizers, whose shadow memory leaves no limit to set.
add_executable(out_of_memory_test out_of_memory_test.cpp)
target_link_libraries(out_of_memory_test PRIVATE swgl GTest::gtest_main)
gtest_discover_tests(out_of_memory_test)
