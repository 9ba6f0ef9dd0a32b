cmake_minimum_required(VERSION 3.25)
project(swgl VERSION 0.1 LANGUAGES C CXX)

# swgl: a software OpenGL 1.x fixed-function implementation. One core shared library (libswgl.so.0)
# holds every entry point; libGL.so.1, libOpenGL.so.0 and libOSMesa.so.8 are thin sonames that depend on
# it, so a process that loads several of them still has exactly one copy of the GL state.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
# Release (-O3): the pixel and lighting loops are written for GCC's -O3 vectoriser and inliner; at
# RelWithDebInfo's -O2 the lit scenes run about 1.4x slower.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# Sanitizers over everything built here (libraries, tests, tools): SWGL_SANITIZE=address,undefined or
# thread, as -fsanitize takes them. A report stops the program (-fno-sanitize-recover), so it fails its
# test; tools/sanitize.sh runs the unit and API tests this way.
set(SWGL_SANITIZE "" CACHE STRING "Sanitizers for every target, as -fsanitize= takes them (empty: none)")
if(SWGL_SANITIZE)
  add_compile_options(-fsanitize=${SWGL_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SWGL_SANITIZE})
endif()

# Every library lands in one folder, so one LD_LIBRARY_PATH entry swaps all of them.
set(SWGL_LIB_DIR ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${SWGL_LIB_DIR})

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SWGL_REGISTRY_DIR /usr/share/khronos-api CACHE PATH "Folder holding gl.xml and glx.xml")

include_directories(${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
add_compile_definitions(GL_GLEXT_PROTOTYPES)

add_subdirectory(src/math)
add_subdirectory(src/raster)
add_subdirectory(src/lighting)
add_subdirectory(src/geometry)
add_subdirectory(src/context)
add_subdirectory(src/api)
add_subdirectory(src/platform)

# The core: all entry points, exported through the version script only.
add_library(swgl SHARED src/platform/core_library.cpp)
set_target_properties(swgl PROPERTIES SOVERSION 0 OUTPUT_NAME swgl)
target_link_libraries(swgl PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,swgl_api,swgl_platform>"
  swgl_context swgl_geometry swgl_lighting swgl_raster swgl_math)
target_link_options(swgl PRIVATE
  -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/exports.map -Wl,-Bsymbolic)
# clang links a sanitizer's runtime into the executable only, so a sanitized shared library leaves its
# hooks undefined until the program supplies them; gcc links the shared runtime into both.
if(NOT (SWGL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  target_link_options(swgl PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(swgl PROPERTIES LINK_DEPENDS ${CMAKE_SOURCE_DIR}/cmake/exports.map)

# The sonames programs look for. Each is an empty library whose only job is to pull in libswgl.so.0;
# --no-as-needed keeps that dependency although nothing in the shim references it.
function(swgl_soname target output soversion)
  add_library(${target} SHARED src/platform/soname_shim.c)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} SOVERSION ${soversion}
    BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
  target_link_options(${target} PRIVATE -Wl,--no-as-needed)
  target_link_libraries(${target} PRIVATE swgl)
endfunction()
swgl_soname(swgl_libGL GL 1)
swgl_soname(swgl_libOpenGL OpenGL 0)
swgl_soname(swgl_libOSMesa OSMesa 8)
swgl_soname(swgl_libEGL EGL 1)

enable_testing()
add_subdirectory(tests)
add_subdirectory(demos)
add_subdirectory(bench)
