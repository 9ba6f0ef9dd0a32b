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
  polygon_offset.cpp
  line_stipple.cpp
  stencil.cpp
  triangle.cpp)
find_package(Threads REQUIRED)
target_link_libraries(swgl_raster PUBLIC swgl_math Threads::Threads)
