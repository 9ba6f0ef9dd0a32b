add_library(swgl_raster STATIC
  accum.cpp
  blend.cpp
  clear.cpp
  fragment_ops.cpp
  fragment_shading.cpp
  texture.cpp
  line.cpp
  line_avx2.cpp
  line_quad.cpp
  lit_lanes_batch.cpp
  parallel_raster.cpp
  pixel_rect.cpp
  point.cpp
  simple_span.cpp
  simple_span_avx2.cpp
  simple_batch_avx2.cpp
  simple_span_avx512.cpp
  polygon_offset.cpp
  line_stipple.cpp
  stencil.cpp
  triangle.cpp)
# The AVX2 and AVX-512 kernels (triangles, thin lines) are the only code built for more than the baseline; each runs only where
# the CPU has its instruction set. No FMA and no contraction: every lane must round exactly as the
# scalar path does. GCC 12's own AVX-512 intrinsics trip -Wmaybe-uninitialized inside its headers
# (their _mm512_undefined_* placeholders; GCC bug 105593), hence the switch for that file.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(simple_span_avx2.cpp simple_batch_avx2.cpp line_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx2;-ffp-contract=off")
  set_source_files_properties(simple_span_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-mavx512f;-mno-fma;-ffp-contract=off;-Wno-maybe-uninitialized")
endif()
find_package(Threads REQUIRED)
target_link_libraries(swgl_raster PUBLIC swgl_math Threads::Threads)
