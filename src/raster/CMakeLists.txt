add_library(swgl_raster STATIC triangle.cpp)
target_link_libraries(swgl_raster PUBLIC swgl_math)
