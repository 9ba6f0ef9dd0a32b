# A consumer project of an installed swgl (tests/link/link_test.py builds it with
# CMAKE_PREFIX_PATH=PREFIX): osmesa_clear through find_package(swgl), glx_clear through CMake's own
# find_package(OpenGL), which must find swgl's libraries under the prefix, not the system's.
cmake_minimum_required(VERSION 3.16)
project(swgl_consumer C)
find_package(swgl REQUIRED)
add_executable(osmesa_clear ../programs/osmesa_clear.c)
target_link_libraries(osmesa_clear PRIVATE swgl::OSMesa)

find_package(OpenGL REQUIRED COMPONENTS OpenGL GLX)
find_package(X11 REQUIRED)
add_executable(glx_clear ../programs/glx_clear.c)
target_link_libraries(glx_clear PRIVATE OpenGL::GL X11::X11)
file(WRITE ${CMAKE_BINARY_DIR}/found_libraries.txt
  "OPENGL_opengl_LIBRARY=${OPENGL_opengl_LIBRARY}\nOPENGL_glx_LIBRARY=${OPENGL_glx_LIBRARY}\nOPENGL_INCLUDE_DIR=${OPENGL_INCLUDE_DIR}\n")
