add_library(swgl_geometry STATIC
  clip.cpp
  pipeline.cpp
  viewport.cpp
)
target_link_libraries(swgl_geometry PUBLIC swgl_lighting swgl_raster swgl_math)
