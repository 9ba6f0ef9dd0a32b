add_library(swgl_context STATIC
  accum_buffer.cpp
  array_fetch.cpp
  attrib_stack.cpp
  begin_end.cpp
  buffer_objects.cpp
  capabilities.cpp
  context.cpp
  current.cpp
  derive_fragment.cpp
  derive_texture.cpp
  display_list.cpp
  draw_buffers.cpp
  evaluate.cpp
  evaluators.cpp
  framebuffer.cpp
  point_parameters.cpp
  get_table.cpp
  select_feedback.cpp
  texture_objects.cpp
  texture_unpack.cpp
  validate.cpp
)
target_link_libraries(swgl_context PUBLIC swgl_geometry swgl_raster swgl_math)
