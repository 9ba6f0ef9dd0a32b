# Programs built against swgl the ways users build them (tests/link/link_test.py): linked against the
# build tree with plain cc, against an installed prefix through cc, pkg-config, find_package(swgl) and
# find_package(OpenGL), run through swgl-run, and the Debian package's file list.
find_program(SWGL_XVFB_FOR_LINK Xvfb)
if(NOT SWGL_XVFB_FOR_LINK)
  message(STATUS "Xvfb not found: link tests skipped")
  return()
endif()
set(link_test ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/link_test.py)
add_test(NAME link.exports COMMAND ${link_test} exports ${CMAKE_BINARY_DIR})
foreach(way osmesa gl glut opengl_glx egl)
  add_test(NAME link.build_tree.${way} COMMAND ${link_test} build-tree ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${way})
endforeach()
add_test(NAME link.install COMMAND ${link_test} install ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME link.deb COMMAND ${link_test} deb ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(link.exports link.build_tree.osmesa link.build_tree.gl link.build_tree.glut
  link.build_tree.opengl_glx link.build_tree.egl PROPERTIES LABELS "link" TIMEOUT 60)
# The install and the package each copy the whole install tree: one at a time (RESOURCE_LOCK), not
# beside glvnd.install either.
set_tests_properties(link.install link.deb PROPERTIES LABELS "link;install" TIMEOUT 300
  RESOURCE_LOCK swgl_install)
