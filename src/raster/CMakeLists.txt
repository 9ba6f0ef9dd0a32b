add_library(swgl_raster STATIC
  blend.cpp
  clear.cpp
  fragment_ops.cpp
  fragment_shading.cpp
  texture.cpp
  line.cpp
  parallel_raster.cpp
  pixel_rect.cpp
  point.cpp
  simple_span.cpp
  simple_span_avx2.cpp
  polygon_offset.cpp
  line_stipple.cpp
  stencil.cpp
  triangle.cpp)
# The AVX2 span is the only code built for more than the baseline; it runs only where the CPU has AVX2.
# No FMA and no contraction: every lane must round exactly as the scalar path does.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(simple_span_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
endif()
find_package(Threads REQUIRED)
target_link_libraries(swgl_raster PUBLIC swgl_math Threads::Threads)
