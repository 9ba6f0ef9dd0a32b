add_library(swgl_lighting STATIC
  lighting_eight_wide.cpp
  lighting_model.cpp
  per_pixel_lighting.cpp
)
# The eight-wide lighting is the module's only code built for more than the baseline; it runs only where
# the CPU has AVX2. No FMA and no contraction: every lane must round exactly as the scalar code does.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
  set_source_files_properties(lighting_eight_wide.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
endif()
target_link_libraries(swgl_lighting PUBLIC swgl_raster swgl_math)
