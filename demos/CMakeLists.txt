# Demos. render_demos draws the demo scenes headless through our OSMesa API into PNG files (the
# README's main job). It links libswgl directly, so it always runs on our library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(render_demos render_demos.cpp)
target_link_libraries(render_demos PRIVATE swgl PkgConfig::OIIO)
