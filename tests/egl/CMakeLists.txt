# EGL on a private Xvfb per test: an EGL program of ours linked against the system's libEGL.so.1 and
# libGL.so.1, and unmodified xscreensaver-gl hacks, all run on our libraries through LD_LIBRARY_PATH.
# Label `egl`: they start uninstrumented programs, so a sanitizer build leaves them out.
set_property(DIRECTORY PROPERTY LABELS egl)
if(NOT TARGET swgl_xvfb_helper)
  message(STATUS "Xvfb not found: EGL tests skipped")
  return()
endif()
find_library(SWGL_SYSTEM_EGL EGL)
find_path(SWGL_EGL_INCLUDE EGL/egl.h)
if(NOT SWGL_SYSTEM_EGL OR NOT SWGL_EGL_INCLUDE)
  message(STATUS "libegl-dev not found: EGL tests skipped")
  return()
endif()

# LEGACY: the smoke test must need libGL.so.1 (swapped for ours), not glvnd's libOpenGL.so.0 + libGLX.so.0.
set(OpenGL_GL_PREFERENCE LEGACY)
find_package(OpenGL REQUIRED)

set(egl_test_environment "LD_LIBRARY_PATH=${SWGL_LIB_DIR}")
# The Xvfb helper of the GLX tests, and its header.
include_directories(${CMAKE_SOURCE_DIR}/tests/glx)

add_executable(egl_smoke_test egl_smoke_test.cpp)
target_link_libraries(egl_smoke_test PRIVATE swgl_xvfb_helper ${SWGL_SYSTEM_EGL} OpenGL::GL GTest::gtest_main)
add_dependencies(egl_smoke_test swgl swgl_libEGL swgl_libGL)
gtest_discover_tests(egl_smoke_test PROPERTIES ENVIRONMENT "${egl_test_environment}" TIMEOUT 30)

# The hacks get LD_LIBRARY_PATH from the test itself (the test program runs on the system's libraries).
add_executable(xscreensaver_hacks_test xscreensaver_hacks_test.cpp)
target_compile_definitions(xscreensaver_hacks_test PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}")
target_link_libraries(xscreensaver_hacks_test PRIVATE swgl_xvfb_helper GTest::gtest_main)
add_dependencies(xscreensaver_hacks_test swgl swgl_libEGL swgl_libGL swgl_libOpenGL)
gtest_discover_tests(xscreensaver_hacks_test PROPERTIES TIMEOUT 60)

find_package(glfw3 QUIET)
if(glfw3_FOUND)
  add_executable(glfw_egl_test glfw_egl_test.cpp)
  target_link_libraries(glfw_egl_test PRIVATE swgl_xvfb_helper glfw OpenGL::GL GTest::gtest_main)
  add_dependencies(glfw_egl_test swgl swgl_libEGL swgl_libGL)
  gtest_discover_tests(glfw_egl_test PROPERTIES ENVIRONMENT "${egl_test_environment}" TIMEOUT 30)
endif()
