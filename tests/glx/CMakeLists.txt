# GLX on a private Xvfb per test: mesa-utils programs (glxinfo, glxgears), a GLX program and a GLFW
# program of ours, all on the built libGL.so.1 through LD_LIBRARY_PATH, as a user would run them.
# Label `glx`: they start uninstrumented programs, so a sanitizer build leaves them out.
set_property(DIRECTORY PROPERTY LABELS glx)
find_package(X11 REQUIRED)
# LEGACY: the test program must need libGL.so.1 (which LD_LIBRARY_PATH swaps for ours), not glvnd's
# libOpenGL.so.0 + libGLX.so.0, which would bind its glX* calls to the system's GLX.
set(OpenGL_GL_PREFERENCE LEGACY)
find_package(OpenGL REQUIRED)
find_package(glfw3 QUIET)
find_program(SWGL_XVFB Xvfb)
if(NOT SWGL_XVFB)
  message(STATUS "Xvfb not found: GLX tests skipped")
  return()
endif()

add_library(swgl_xvfb_helper STATIC xvfb_server.cpp)
target_link_libraries(swgl_xvfb_helper PUBLIC X11::X11)

set(glx_test_environment "LD_LIBRARY_PATH=${SWGL_LIB_DIR}")

add_executable(glx_programs_test glx_programs_test.cpp)
target_compile_definitions(glx_programs_test PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}")
target_link_libraries(glx_programs_test PRIVATE swgl_xvfb_helper GTest::gtest_main)
add_dependencies(glx_programs_test swgl swgl_libGL)
gtest_discover_tests(glx_programs_test PROPERTIES TIMEOUT 60)

# Linked against the system's libGL (the program a user has), run on ours.
add_executable(glx_smoke_test glx_smoke_test.cpp)
target_link_libraries(glx_smoke_test PRIVATE swgl_xvfb_helper OpenGL::GL GTest::gtest_main)
add_dependencies(glx_smoke_test swgl swgl_libGL)
gtest_discover_tests(glx_smoke_test PROPERTIES ENVIRONMENT "${glx_test_environment}" TIMEOUT 30)

add_executable(glx_front_buffer_test front_buffer_test.cpp)
target_link_libraries(glx_front_buffer_test PRIVATE swgl_xvfb_helper OpenGL::GL GTest::gtest_main)
add_dependencies(glx_front_buffer_test swgl swgl_libGL)
gtest_discover_tests(glx_front_buffer_test PROPERTIES ENVIRONMENT "${glx_test_environment}" TIMEOUT 30)

if(glfw3_FOUND)
  add_executable(glfw_smoke_test glfw_smoke_test.cpp)
  target_link_libraries(glfw_smoke_test PRIVATE swgl_xvfb_helper glfw GTest::gtest_main)
  add_dependencies(glfw_smoke_test swgl swgl_libGL)
  gtest_discover_tests(glfw_smoke_test PROPERTIES ENVIRONMENT "${glx_test_environment}" TIMEOUT 30)
endif()

find_library(SWGL_GLUT_LIBRARY glut)
find_path(SWGL_GLUT_INCLUDE GL/freeglut.h)
if(SWGL_GLUT_LIBRARY AND SWGL_GLUT_INCLUDE)
  add_executable(glut_smoke_test glut_smoke_test.cpp)
  target_link_libraries(glut_smoke_test PRIVATE swgl_xvfb_helper ${SWGL_GLUT_LIBRARY} OpenGL::GL GTest::gtest_main)
  add_dependencies(glut_smoke_test swgl swgl_libGL)
  gtest_discover_tests(glut_smoke_test PROPERTIES ENVIRONMENT "${glx_test_environment}" TIMEOUT 30)
endif()
