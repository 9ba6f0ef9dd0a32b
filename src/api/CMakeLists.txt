add_library(swgl_api STATIC generated/gl_stubs.cpp generated/gl_proc_table.cpp)
target_link_libraries(swgl_api PUBLIC swgl_context)
