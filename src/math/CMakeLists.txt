add_library(swgl_math STATIC mat4.cpp)
