# Lighting accuracy: the float fast path (src/lighting) and the rendered images against the plain
# double-precision reference in tests/reference.

# The reference needs only the plain state structs (header-only), so it links nothing of swgl and can sit
# next to either the static lighting library or the shared libswgl.
add_library(swgl_lighting_reference STATIC ${CMAKE_SOURCE_DIR}/tests/reference/lighting_reference.cpp)
target_include_directories(swgl_lighting_reference PUBLIC ${CMAKE_SOURCE_DIR}/tests)

# A lit sphere rendered through libswgl's OSMesa API, and the same sphere ray-cast and lit in double.
add_library(swgl_lit_sphere STATIC ${CMAKE_SOURCE_DIR}/tests/reference/lit_sphere.cpp)
target_link_libraries(swgl_lit_sphere PUBLIC swgl swgl_lighting_reference)

# evaluateLighting against the reference: random scenes and the named edge cases.
add_executable(lighting_unit_test random_lighting_test.cpp edge_case_test.cpp normal_fog_test.cpp
                                  eight_wide_lighting_test.cpp power_test.cpp)
target_link_libraries(lighting_unit_test PRIVATE swgl_lighting swgl_lighting_reference GTest::gtest_main)
gtest_discover_tests(lighting_unit_test)

# Per-pixel (GL_PHONG_WIN) and Gouraud images of a sphere against the per-pixel reference, plus the
# non-finite inputs through the whole pipeline.
add_executable(lighting_image_test sphere_image_test.cpp pipeline_finite_test.cpp)
target_link_libraries(lighting_image_test PRIVATE swgl_lit_sphere GTest::gtest_main)
gtest_discover_tests(lighting_image_test)
