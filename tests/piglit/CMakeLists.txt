# piglit's GL 1.0-1.5 tests on our libGL.so.1 and on Mesa (as GL 1.5) in the same run, each on a
# private Xvfb (run_piglit.py). CTest runs the REQUIRED tests plus every second test of the rest (about a
# minute and a half); the full list (about 3.5 minutes on 2 cores) is a manual command, see README.md.
find_package(Python3 COMPONENTS Interpreter)
find_program(SWGL_XVFB Xvfb)
find_program(SWGL_PIGLIT_GLINFO glinfo PATHS /usr/lib/x86_64-linux-gnu/piglit/bin NO_DEFAULT_PATH)
if(NOT Python3_Interpreter_FOUND OR NOT SWGL_XVFB OR NOT SWGL_PIGLIT_GLINFO)
  message(STATUS "piglit, Xvfb or python3 not found: piglit tests skipped")
  return()
endif()

add_test(NAME piglit.gl1x
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_piglit.py
                 --lib-dir ${SWGL_LIB_DIR} --out ${CMAKE_BINARY_DIR}/piglit --subset)
set_tests_properties(piglit.gl1x PROPERTIES LABELS "piglit;glx" TIMEOUT 300 PROCESSORS 2)
