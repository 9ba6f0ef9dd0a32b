# Benchmarks run side by side with Mesa's OSMesa. See README.md.
add_subdirectory(scenes)

# Lighting accuracy of flat / Gouraud / Phong against the per-pixel double reference (PNG + HTML).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(lighting_accuracy lighting_accuracy.cpp)
target_link_libraries(lighting_accuracy PRIVATE swgl_lit_sphere PkgConfig::OIIO)
