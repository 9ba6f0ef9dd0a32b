# Benchmarks run side by side with Mesa's OSMesa. See README.md.
add_subdirectory(scenes)
