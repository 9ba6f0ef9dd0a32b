# Every test below carries the label `unit` (ctest -L unit; tools/sanitize.sh runs unit and api).
set_property(DIRECTORY PROPERTY LABELS unit)
add_subdirectory(math)
add_subdirectory(geometry)
add_subdirectory(raster)
add_subdirectory(context)
add_subdirectory(lighting)
