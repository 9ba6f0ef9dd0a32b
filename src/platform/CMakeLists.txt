# The window-system side: OSMesa and GLX over Xlib (later EGL). Linked into libswgl as a whole archive, like
# swgl_api, whose proc table it uses through the global include path.
add_library(swgl_platform STATIC
  osmesa/osmesa.cpp
  osmesa/osmesa_surface.cpp
  glx/drawable_record.cpp
  glx/fb_config.cpp
  glx/glx_api.cpp
  glx/glx_context.cpp
  glx/glx_drawables_api.cpp
  glx/glx_extensions_api.cpp
  glx/glx_fbconfig_api.cpp
  glx/glx_proc_address.cpp
  glx/glx_unsupported.cpp
  glx/presenter.cpp
  glx/registry.cpp
  glx/x_font.cpp
  glx/x_protocol.cpp
  egl/egl_config.cpp
  egl/egl_context.cpp
  egl/egl_context_api.cpp
  egl/egl_display.cpp
  egl/egl_display_api.cpp
  egl/egl_proc_address.cpp
  egl/egl_surface_api.cpp
  egl/egl_unsupported.cpp
  egl/x_window.cpp
)
# EGL is compiled against the system's EGL/egl.h (libegl-dev): khronos-api on Debian 12 ships no egl.xml
# to generate it from.
# GLX presents through Xlib, with MIT-SHM from libXext where the display offers it.
find_package(X11 REQUIRED)
target_link_libraries(swgl_platform PUBLIC swgl_context X11::X11 X11::Xext)
# The vendor libraries link the core shared library, which the fuzz build does not make.
if(NOT SWGL_FUZZ)
  add_subdirectory(glvnd)
endif()
