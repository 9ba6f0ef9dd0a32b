# Conformance scenes rendered through the OSMesa API and compared pixel by pixel with Mesa's OSMesa
# (llvmpipe and softpipe) in the same run. See README.md.

# Every test here carries the label `conformance` (the per-scene tests name it themselves as well).
set_property(DIRECTORY PROPERTY LABELS conformance)

find_package(PkgConfig REQUIRED)
pkg_check_modules(SWGL_CONF_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Mesa's library, linked by path so that the runner records only `NEEDED libOSMesa.so.8`; the dynamic
# loader then decides at run time whose library that is (LD_LIBRARY_PATH=${SWGL_LIB_DIR} gives ours).
find_file(SWGL_MESA_OSMESA libOSMesa.so.8 PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib REQUIRED
  NO_DEFAULT_PATH)

add_library(conformance_images STATIC image.cpp image_diff.cpp scene_comparison.cpp report.cpp ratchet.cpp)
target_link_libraries(conformance_images PUBLIC PkgConfig::SWGL_CONF_OIIO)

add_executable(conformance_compare compare_main.cpp)
target_link_libraries(conformance_compare PRIVATE conformance_images)
add_executable(conformance_verdict verdict_main.cpp)

# One file per feature group; a new group is one file here plus one line in catalogue.cpp.
set(CONFORMANCE_SCENE_SOURCES
  scene_helpers.cpp
  scenes_primitives.cpp
  scenes_clipping.cpp
  scenes_depth.cpp
  scenes_polygon.cpp
  scenes_coverage.cpp
  scenes_framebuffer.cpp
  scenes_transform.cpp
  scenes_arrays.cpp
  scenes_readback.cpp
  scenes_robustness.cpp
  scenes_texture.cpp
  lit_geometry.cpp
  scenes_lighting.cpp
  scenes_lighting_spot.cpp
  scenes_material.cpp
  scenes_fog.cpp
  scenes_offset.cpp
  scenes_pixels.cpp
  scenes_evaluators.cpp
  scenes_secondary.cpp
  scenes_blend.cpp
  scenes_accum.cpp
  scenes_point_parameters.cpp)
add_executable(conformance_runner runner_main.cpp catalogue.cpp ${CONFORMANCE_SCENE_SOURCES})
target_link_libraries(conformance_runner PRIVATE conformance_images ${SWGL_MESA_OSMESA})

# The scene names live only in the catalogue: after each link the runner lists them, and the list
# becomes one CTest test per scene (read by ctest through TEST_INCLUDE_FILES below).
set(CONFORMANCE_IMAGES ${CMAKE_CURRENT_BINARY_DIR}/images)
set(CONFORMANCE_REPORT ${CMAKE_BINARY_DIR}/conformance_report)
set(CONFORMANCE_SCENE_LIST ${CMAKE_CURRENT_BINARY_DIR}/scenes.txt)
set(CONFORMANCE_SCENE_TESTS ${CMAKE_CURRENT_BINARY_DIR}/scene_tests.cmake)
add_custom_command(TARGET conformance_runner POST_BUILD
  COMMAND ${CMAKE_COMMAND}
    -DRUNNER=$<TARGET_FILE:conformance_runner>
    -DVERDICT=$<TARGET_FILE:conformance_verdict>
    -DVERDICTS=${CONFORMANCE_REPORT}/verdicts.txt
    -DSCENE_LIST=${CONFORMANCE_SCENE_LIST}
    -DOUTPUT=${CONFORMANCE_SCENE_TESTS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_scene_tests.cmake
  BYPRODUCTS ${CONFORMANCE_SCENE_LIST} ${CONFORMANCE_SCENE_TESTS}
  VERBATIM)

# Building the runner builds everything its tests need: the comparer and our libraries.
add_dependencies(conformance_runner conformance_compare conformance_verdict)
if(TARGET swgl_libOSMesa)
  add_dependencies(conformance_runner swgl_libOSMesa)
endif()

# Three renders, each a fixture. Mesa's images are made in the same run, never stored.
add_test(NAME conformance.render.llvmpipe
  COMMAND conformance_runner --out ${CONFORMANCE_IMAGES}/llvmpipe --expect-renderer llvmpipe)
set_tests_properties(conformance.render.llvmpipe PROPERTIES
  FIXTURES_SETUP conformance_llvmpipe ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
add_test(NAME conformance.render.softpipe
  COMMAND conformance_runner --out ${CONFORMANCE_IMAGES}/softpipe --expect-renderer softpipe)
set_tests_properties(conformance.render.softpipe PROPERTIES
  FIXTURES_SETUP conformance_softpipe ENVIRONMENT "GALLIUM_DRIVER=softpipe")
# --expect-lib-dir fails the render (and so every scene) if the loader fell back to Mesa's library.
add_test(NAME conformance.render.swgl
  COMMAND conformance_runner --out ${CONFORMANCE_IMAGES}/swgl --expect-lib-dir ${SWGL_LIB_DIR})
set_tests_properties(conformance.render.swgl PROPERTIES
  FIXTURES_SETUP conformance_swgl ENVIRONMENT "LD_LIBRARY_PATH=${SWGL_LIB_DIR}")

# Every glBegin/glEnd and evaluator mesh drawn in pieces of 5 vertices (SWGL_STREAM_BLOCK,
# src/geometry/primitive_stream.h) must give every scene the bytes of the default render.
add_test(NAME conformance.render.swgl_split
  COMMAND conformance_runner --out ${CONFORMANCE_IMAGES}/swgl_split --expect-lib-dir ${SWGL_LIB_DIR})
set_tests_properties(conformance.render.swgl_split PROPERTIES
  FIXTURES_SETUP conformance_swgl_split ENVIRONMENT "LD_LIBRARY_PATH=${SWGL_LIB_DIR};SWGL_STREAM_BLOCK=5")
add_test(NAME conformance.split_begin_end_same_bytes
  COMMAND ${CMAKE_COMMAND} -DEXPECTED=${CONFORMANCE_IMAGES}/swgl -DACTUAL=${CONFORMANCE_IMAGES}/swgl_split
    -P ${CMAKE_CURRENT_SOURCE_DIR}/same_files.cmake)
set_tests_properties(conformance.split_begin_end_same_bytes PROPERTIES
  FIXTURES_REQUIRED "conformance_swgl;conformance_swgl_split" LABELS conformance)

# One comparison of every scene writes the report and the verdicts; the per-scene tests
# (conformance.<scene>, generated from the catalogue) each read their own verdict.
set(CONFORMANCE_ALL_FIXTURES "conformance_llvmpipe;conformance_softpipe;conformance_swgl")
add_test(NAME conformance.compare
  COMMAND conformance_compare report --scene-list ${CONFORMANCE_SCENE_LIST}
    --llvmpipe ${CONFORMANCE_IMAGES}/llvmpipe --softpipe ${CONFORMANCE_IMAGES}/softpipe
    --candidate ${CONFORMANCE_IMAGES}/swgl --out ${CONFORMANCE_REPORT}
    --ratchet ${CMAKE_CURRENT_SOURCE_DIR}/ratchet.txt)
set_tests_properties(conformance.compare PROPERTIES
  FIXTURES_REQUIRED "${CONFORMANCE_ALL_FIXTURES}" FIXTURES_SETUP conformance_verdicts)

# The same mesh drawn through immediate mode, arrays, elements, a display list and buffer objects must
# give the same bytes: these paths share everything after vertex fetch.
set(CONFORMANCE_SAME_MESH
  --scene mesh_immediate --scene mesh_array_element --scene mesh_draw_arrays --scene mesh_elements_ubyte
  --scene mesh_elements_ushort --scene mesh_elements_uint --scene mesh_interleaved
  --scene mesh_display_list --scene mesh_buffer_elements --scene mesh_buffer_interleaved)
foreach(renderer llvmpipe swgl)
  add_test(NAME conformance.same_mesh_all_paths.${renderer}
    COMMAND conformance_compare identical --dir ${CONFORMANCE_IMAGES}/${renderer} ${CONFORMANCE_SAME_MESH})
  set_tests_properties(conformance.same_mesh_all_paths.${renderer} PROPERTIES
    FIXTURES_REQUIRED conformance_${renderer})
endforeach()

# Until the runner has been built there is no scene list; a failing placeholder says so.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/include_scene_tests.cmake
  "if(EXISTS \"${CONFORMANCE_SCENE_TESTS}\")\n"
  "  include(\"${CONFORMANCE_SCENE_TESTS}\")\n"
  "else()\n"
  "  add_test(conformance.scenes_not_built \"${CMAKE_COMMAND}\" -E false)\n"
  "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/include_scene_tests.cmake)

# The comparer's own figures and rule, on synthetic images.
if(TARGET GTest::gtest_main)
  add_executable(conformance_image_diff_test image_diff_test.cpp)
  target_link_libraries(conformance_image_diff_test PRIVATE conformance_images GTest::gtest_main)
  gtest_discover_tests(conformance_image_diff_test TEST_PREFIX conformance.unit.)
endif()
