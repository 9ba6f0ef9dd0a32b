# Unmodified programs through the system's glvnd dispatchers (libGL.so.1, libEGL.so.1) selecting our
# vendor libraries, and PyOpenGL on GLX and EGL, each on a private Xvfb (the helper of tests/glx).
if(NOT TARGET swgl_xvfb_helper)
  message(STATUS "Xvfb missing: glvnd and PyOpenGL tests skipped")
  return()
endif()
include_directories(${CMAKE_SOURCE_DIR}/tests/glx)

function(swgl_glvnd_test target source label)
  add_executable(${target} ${source})
  target_compile_definitions(${target} PRIVATE SWGL_LIB_DIR="${SWGL_LIB_DIR}" SWGL_GLVND_DIR="${SWGL_GLVND_DIR}"
    SWGL_EGL_VENDOR_JSON="${SWGL_EGL_VENDOR_JSON}")
  target_link_libraries(${target} PRIVATE swgl_xvfb_helper GTest::gtest_main)
  add_dependencies(${target} ${ARGN})
  # gtest_add_tests (names read from the source) rather than gtest_discover_tests, whose PROPERTIES
  # flatten a list: LABELS must hold two labels.
  gtest_add_tests(TARGET ${target} SOURCES ${source} TEST_LIST tests)
  set_tests_properties(${tests} PROPERTIES LABELS "glvnd;${label}" TIMEOUT 60)
  set(${target}_tests ${tests} PARENT_SCOPE)
endfunction()

# The vendor libraries' tests, where they were built (glvnd's headers present). The two programs of our
# own are linked against the system's libGL.so.1 (LEGACY: not libOpenGL + libGLX) and libEGL.so.1 (found
# by tests/egl) and run with glvnd choosing our vendor.
if(TARGET swgl_glx_vendor)
  swgl_glvnd_test(glvnd_glx_test glvnd_glx_test.cpp glx swgl swgl_glx_vendor)
  swgl_glvnd_test(glvnd_egl_test glvnd_egl_test.cpp egl swgl swgl_egl_vendor)

  set(OpenGL_GL_PREFERENCE LEGACY)
  find_package(OpenGL REQUIRED)
  swgl_glvnd_test(glvnd_glx_api_test glvnd_glx_api_test.cpp glx swgl swgl_glx_vendor)
  target_link_libraries(glvnd_glx_api_test PRIVATE OpenGL::GL)
  set_tests_properties(${glvnd_glx_api_test_tests} PROPERTIES
    ENVIRONMENT "__GLX_VENDOR_LIBRARY_NAME=swgl;LD_LIBRARY_PATH=${SWGL_GLVND_DIR}")
  if(SWGL_SYSTEM_EGL)
    swgl_glvnd_test(glvnd_egl_api_test glvnd_egl_api_test.cpp egl swgl swgl_egl_vendor)
    target_link_libraries(glvnd_egl_api_test PRIVATE ${SWGL_SYSTEM_EGL} OpenGL::GL)
    set_tests_properties(${glvnd_egl_api_test_tests} PROPERTIES
      ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${SWGL_EGL_VENDOR_JSON}")
  endif()

  # The installed vendor files, in a temporary prefix (programs run on them once the core installs too);
  # not where an install folder is absolute, which would install outside that prefix.
  add_test(NAME glvnd.install COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.py
    ${CMAKE_BINARY_DIR} ${SWGL_PREFIX_VENDORDIR} ${SWGL_PREFIX_LIBDIR})
  set_tests_properties(glvnd.install PROPERTIES LABELS "glvnd;install" TIMEOUT 120)
else()
  message(STATUS "glvnd vendor libraries not built: their tests skipped")
endif()

# PyOpenGL (Debian's python3-opengl, for the system's python3) on GLX and EGL, through glvnd's vendor
# selection and through build/lib, each compared with Mesa's llvmpipe in the same run.
foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  execute_process(COMMAND ${candidate} -c "import OpenGL.GL, OpenGL.GLU" RESULT_VARIABLE no_pyopengl
    OUTPUT_QUIET ERROR_QUIET)
  if(no_pyopengl EQUAL 0)
    set(swgl_pyopengl_python ${candidate})
    break()
  endif()
endforeach()
if(NOT swgl_pyopengl_python)
  message(STATUS "PyOpenGL (python3-opengl) not found: PyOpenGL tests skipped")
  return()
endif()
foreach(platform glx egl)
  foreach(route glvnd libdir)
    if(route STREQUAL "glvnd" AND NOT TARGET swgl_glx_vendor)
      continue()
    endif()
    set(test pyopengl.${platform}.${route})
    add_test(NAME ${test} COMMAND ${swgl_pyopengl_python} ${CMAKE_CURRENT_SOURCE_DIR}/pyopengl_test.py
      ${platform} ${route} ${SWGL_LIB_DIR} ${SWGL_GLVND_DIR} ${SWGL_EGL_VENDOR_JSON})
    set(labels "pyopengl;${platform}")
    if(route STREQUAL "glvnd")
      list(APPEND labels glvnd)
    endif()
    set_tests_properties(${test} PROPERTIES LABELS "${labels}" TIMEOUT 60)
  endforeach()
endforeach()
# PYOPENGL_PLATFORM=osmesa, a real OSMesa client: our libOSMesa.so.8 from the build tree and from an
# installed prefix.
foreach(route libdir installed)
  add_test(NAME pyopengl.osmesa.${route} COMMAND ${swgl_pyopengl_python} ${CMAKE_CURRENT_SOURCE_DIR}/pyopengl_test.py
    osmesa ${route} ${SWGL_LIB_DIR} ${SWGL_GLVND_DIR} ${SWGL_EGL_VENDOR_JSON})
  set_tests_properties(pyopengl.osmesa.${route} PROPERTIES LABELS "pyopengl;osmesa" TIMEOUT 120)
endforeach()
set_tests_properties(pyopengl.osmesa.installed PROPERTIES RESOURCE_LOCK swgl_install)
