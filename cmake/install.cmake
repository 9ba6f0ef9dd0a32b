# Install rules, swgl-run and the Debian package. The layout (cmake/install_layout.cmake) is chosen when
# the install runs: prefix by default, debian under cpack.
set(SWGL_INSTALL_TEMPLATES ${CMAKE_SOURCE_DIR}/cmake/install)

install(TARGETS swgl ${SWGL_SONAME_TARGETS} LIBRARY DESTINATION "${SWGL_INSTALL_LIBDIR}")
install(FILES include/GL/gl.h include/GL/glext.h include/GL/glx.h include/GL/osmesa.h
  DESTINATION "\${SWGL_INCLUDEDIR}/GL")

# swgl-run --info's probe: plain C against the OSMesa API it dlopens.
add_executable(swgl_probe tools/swgl-run/swgl_probe.c)
set_target_properties(swgl_probe PROPERTIES OUTPUT_NAME swgl-probe RUNTIME_OUTPUT_DIRECTORY
  ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(swgl_probe PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS swgl_probe RUNTIME DESTINATION "\${SWGL_LIBEXECDIR}")

install(CODE "
  set(SWGL_INSTALL_TEMPLATES \"${SWGL_INSTALL_TEMPLATES}\")
  set(SWGL_VERSION \"${PROJECT_VERSION}\")
  set(SWGL_VERSION_MAJOR \"${PROJECT_VERSION_MAJOR}\")
  include(\"${SWGL_INSTALL_TEMPLATES}/write_install_files.cmake\")
")

# The build tree's own swgl-run (build/bin/swgl-run), on the built libraries.
set(SWGL_RUN_BASE "\"${CMAKE_BINARY_DIR}\"")
file(RELATIVE_PATH SWGL_RUN_LIBDIR ${CMAKE_BINARY_DIR} ${SWGL_LIB_DIR})
set(SWGL_RUN_VENDORDIR ${SWGL_RUN_LIBDIR}/glvnd)
set(SWGL_RUN_PROBE bin/swgl-probe)
set(SWGL_RUN_EGL_JSON ${SWGL_RUN_VENDORDIR}/swgl_egl_vendor.json)
configure_file(${SWGL_INSTALL_TEMPLATES}/swgl-run.in ${CMAKE_BINARY_DIR}/bin/swgl-run @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# cpack -G DEB: the same install in the debian layout.
set(CPACK_PACKAGE_NAME swgl)
set(CPACK_PACKAGE_VENDOR swgl)
set(CPACK_PACKAGE_CONTACT "swgl developers <swgl@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "software OpenGL 1.x: drop-in libOSMesa, libGL (GLX), libOpenGL, libEGL and glvnd vendor libraries")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_CUSTOM_INSTALL_VARIABLES SWGL_PACKAGE_LAYOUT=debian)
set(CPACK_DEBIAN_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libstdc++6, libx11-6, libxext6, libglvnd0")
include(CPack)
