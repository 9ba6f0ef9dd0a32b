# Demos. The scenes (scene_*.cpp) are shared: render_demos draws them headless through our OSMesa API
# into PNG files (the README's main job), and the GLFW programs draw them in a window.
#
# Everything here links libswgl directly, so every gl* call resolves to our library. The GLFW programs
# do not link a libGL: GLFW dlopens libGL.so.1 for GLX at run time, and LD_LIBRARY_PATH=<build>/lib makes
# that ours too (one libswgl.so.0 in the process, so one GL state).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)

add_library(swgl_demo_scenes STATIC materials.cpp scene_lighting.cpp scene_gears.cpp png_image.cpp)
target_link_libraries(swgl_demo_scenes PUBLIC swgl PkgConfig::OIIO)

add_executable(render_demos render_demos.cpp)
target_link_libraries(render_demos PRIVATE swgl_demo_scenes)

add_executable(check_png check_png.cpp)
target_link_libraries(check_png PRIVATE PkgConfig::OIIO)

# Label `demos` (the GLFW ones start programs on X, which a sanitizer build leaves out).
set_property(DIRECTORY PROPERTY LABELS demos)

# The number of images render_demos writes: 3 small scenes, 3 shading models, 7 variations,
# 16 material presets, 2 gears views.
add_test(NAME demos.render_demos
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/render_demos_test.sh $<TARGET_FILE:render_demos>
          $<TARGET_FILE:check_png> 31)

if(NOT GLFW_FOUND)
  message(STATUS "demos: glfw3 not found; the GLFW demos are not built")
  return()
endif()

add_library(swgl_demo_glfw STATIC glfw_app.cpp)
target_link_libraries(swgl_demo_glfw PUBLIC swgl_demo_scenes PkgConfig::GLFW)
foreach(demo lighting_explorer gears)
  add_executable(${demo} ${demo}.cpp)
  target_link_libraries(${demo} PRIVATE swgl_demo_glfw)
  add_dependencies(${demo} swgl_libGL) # what GLFW dlopens at run time
endforeach()

find_program(XVFB_EXECUTABLE Xvfb)
if(NOT XVFB_EXECUTABLE)
  message(STATUS "demos: Xvfb not found; the GLFW demo tests are not registered")
  return()
endif()
foreach(demo lighting_explorer gears)
  add_test(NAME demos.glfw.${demo}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/glfw_demo_test.sh $<TARGET_FILE:${demo}>
            $<TARGET_FILE:check_png> ${SWGL_LIB_DIR} ${CMAKE_CURRENT_BINARY_DIR}/screenshots/${demo}.png)
  # The window needs libGL.so.1 (GLX) from our build, not only libswgl.
  set_tests_properties(demos.glfw.${demo} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180
    REQUIRED_FILES "${SWGL_LIB_DIR}/libGL.so.1")
endforeach()
