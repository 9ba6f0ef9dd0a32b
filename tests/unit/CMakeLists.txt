add_subdirectory(math)
add_subdirectory(geometry)
add_subdirectory(raster)
add_subdirectory(context)
