add_library(swgl_platform STATIC osmesa/osmesa.cpp)
target_link_libraries(swgl_platform PUBLIC swgl_context swgl_api)
