add_library(swgl_geometry STATIC
  clip.cpp
  pipeline.cpp
  primitive_stream.cpp
  texgen.cpp
  viewport.cpp
)
target_link_libraries(swgl_geometry PUBLIC swgl_lighting swgl_raster swgl_math)
