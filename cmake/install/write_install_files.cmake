# Run by `cmake --install` (install(CODE) in cmake/install.cmake), after cmake/install_layout.cmake chose
# SWGL_LIBDIR, SWGL_INCLUDEDIR, SWGL_BINDIR, SWGL_LIBEXECDIR, SWGL_VENDORDIR and SWGL_DATADIR: writes the
# files whose contents name the layout (pkg-config files, the CMake package, swgl-run), each relative to
# where it lies, so the installed tree can be moved.
set(_root "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")

function(swgl_write_configured template destination)
  set(output "${_root}/${destination}")
  message(STATUS "Installing: ${output}")
  configure_file("${template}" "${output}" @ONLY)
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES "${output}")
  set(CMAKE_INSTALL_MANIFEST_FILES "${CMAKE_INSTALL_MANIFEST_FILES}" PARENT_SCOPE)
endfunction()

function(swgl_relative result from_dir to_dir)
  file(RELATIVE_PATH relative "/${from_dir}" "/${to_dir}")
  if(relative STREQUAL "")
    set(relative ".")
  endif()
  set(${result} "${relative}" PARENT_SCOPE)
endfunction()

# pkg-config files named as Mesa and glvnd name theirs.
swgl_relative(SWGL_PC_TO_PREFIX "${SWGL_LIBDIR}/pkgconfig" "")
foreach(_pc gl opengl glx egl osmesa)
  swgl_write_configured("${SWGL_INSTALL_TEMPLATES}/${_pc}.pc.in" "${SWGL_LIBDIR}/pkgconfig/${_pc}.pc")
endforeach()

# The CMake package.
swgl_relative(SWGL_CMAKE_TO_PREFIX "${SWGL_LIBDIR}/cmake/swgl" "")
swgl_write_configured("${SWGL_INSTALL_TEMPLATES}/swglConfig.cmake.in" "${SWGL_LIBDIR}/cmake/swgl/swglConfig.cmake")
swgl_write_configured("${SWGL_INSTALL_TEMPLATES}/swglConfigVersion.cmake.in"
  "${SWGL_LIBDIR}/cmake/swgl/swglConfigVersion.cmake")

# swgl-run, which finds the libraries from its own folder.
swgl_relative(SWGL_RUN_LIBDIR "${SWGL_BINDIR}" "${SWGL_LIBDIR}")
swgl_relative(SWGL_RUN_VENDORDIR "${SWGL_BINDIR}" "${SWGL_VENDORDIR}")
swgl_relative(SWGL_RUN_LIBEXECDIR "${SWGL_BINDIR}" "${SWGL_LIBEXECDIR}")
swgl_relative(SWGL_RUN_DATADIR "${SWGL_BINDIR}" "${SWGL_DATADIR}")
set(SWGL_RUN_PROBE "${SWGL_RUN_LIBEXECDIR}/swgl-probe")
set(SWGL_RUN_EGL_JSON "${SWGL_RUN_DATADIR}/glvnd/egl_vendor.d/50_swgl.json")
set(SWGL_RUN_BASE "$(dirname \"$(readlink -f \"$0\")\")")
swgl_write_configured("${SWGL_INSTALL_TEMPLATES}/swgl-run.in" "${SWGL_BINDIR}/swgl-run")
file(CHMOD "${_root}/${SWGL_BINDIR}/swgl-run" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
  GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
