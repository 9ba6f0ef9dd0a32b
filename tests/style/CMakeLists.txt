# The tree's C and C++ files as the repository's .clang-format lays them out (check_format.py).
find_program(SWGL_CLANG_FORMAT clang-format)
if(NOT SWGL_CLANG_FORMAT)
  message(STATUS "clang-format not found: style test skipped")
  return()
endif()
add_test(NAME style.clang_format
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_format.py ${CMAKE_SOURCE_DIR} ${SWGL_CLANG_FORMAT})
set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 120)
