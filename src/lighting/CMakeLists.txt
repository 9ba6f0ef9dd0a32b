add_library(swgl_lighting STATIC
  lighting_model.cpp
  per_pixel_lighting.cpp
)
target_link_libraries(swgl_lighting PUBLIC swgl_raster swgl_math)
