# The window-system side: OSMesa (later GLX and EGL). Linked into libswgl as a whole archive, like
# swgl_api, whose proc table it uses through the global include path.
add_library(swgl_platform STATIC
  osmesa/osmesa.cpp
  osmesa/osmesa_surface.cpp
)
target_link_libraries(swgl_platform PUBLIC swgl_context)
