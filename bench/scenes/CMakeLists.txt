# swgl_bench: the benchmark scenes. Linked to Mesa's libOSMesa.so.8 by path, so that it records only
# `NEEDED libOSMesa.so.8` and LD_LIBRARY_PATH=${SWGL_LIB_DIR} swaps in ours at run time (as the
# conformance runner does).
find_file(SWGL_BENCH_MESA_OSMESA libOSMesa.so.8 PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib REQUIRED
  NO_DEFAULT_PATH)

add_executable(swgl_bench main.cpp catalogue.cpp image_file.cpp lights.cpp mesh.cpp scenes_lit.cpp
  scenes_other.cpp scenes_streamed.cpp)
target_link_libraries(swgl_bench PRIVATE ${SWGL_BENCH_MESA_OSMESA})
# Building the benchmark builds the library it measures.
if(TARGET swgl_libOSMesa)
  add_dependencies(swgl_bench swgl_libOSMesa)
endif()
