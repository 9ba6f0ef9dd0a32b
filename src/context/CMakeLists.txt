add_library(swgl_context STATIC context.cpp)
target_link_libraries(swgl_context PUBLIC swgl_geometry swgl_raster swgl_math)
