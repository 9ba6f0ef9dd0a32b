add_library(swgl_raster STATIC
  blend.cpp
  clear.cpp
  fragment_ops.cpp
  fragment_shading.cpp
  texture.cpp
  line.cpp
  point.cpp
  stencil.cpp
  triangle.cpp)
target_link_libraries(swgl_raster PUBLIC swgl_math)
