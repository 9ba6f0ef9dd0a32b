# Where `cmake --install` puts everything, decided when it runs, not at configure time, so that one build
# folder serves both layouts:
#   prefix (default; cmake --install build --prefix PREFIX): libswgl.so.0 and our sonames in
#     PREFIX/<libdir> beside their development links, where find_package(OpenGL), pkg-config and
#     cc -L find them; glvnd vendor libraries in PREFIX/<libdir>/glvnd (a folder of their own, so that
#     pointing LD_LIBRARY_PATH at them does not also swap libGL.so.1); headers in PREFIX/include.
#   debian (cpack -G DEB sets SWGL_PACKAGE_LAYOUT=debian): the libraries in their own folder of the
#     multiarch path, /usr/lib/<triplet>/swgl, never over Mesa's or glvnd's files; the vendor libraries
#     in /usr/lib/<triplet>, where glvnd's dlopen finds them; headers in /usr/include/swgl.
# install() destinations name these as install-time variables ("\${SWGL_LIBDIR}"); RUNPATHs cannot be
# install-time (CMake escapes them), so the vendor libraries carry both relative paths.
include(GNUInstallDirs)
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(SWGL_DEBIAN_MULTIARCH_DIR lib/${CMAKE_LIBRARY_ARCHITECTURE})
else()
  set(SWGL_DEBIAN_MULTIARCH_DIR lib)
endif()
set(SWGL_PREFIX_LIBDIR ${CMAKE_INSTALL_LIBDIR})
set(SWGL_PREFIX_VENDORDIR ${CMAKE_INSTALL_LIBDIR}/glvnd)

install(CODE "
  if(SWGL_PACKAGE_LAYOUT STREQUAL \"debian\")
    set(SWGL_LIBDIR \"${SWGL_DEBIAN_MULTIARCH_DIR}/swgl\")
    set(SWGL_VENDORDIR \"${SWGL_DEBIAN_MULTIARCH_DIR}\")
    set(SWGL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}/swgl\")
  else()
    set(SWGL_LIBDIR \"${SWGL_PREFIX_LIBDIR}\")
    set(SWGL_VENDORDIR \"${SWGL_PREFIX_VENDORDIR}\")
    set(SWGL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  endif()
  set(SWGL_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
  set(SWGL_LIBEXECDIR \"${CMAKE_INSTALL_LIBEXECDIR}/swgl\")
  set(SWGL_DATADIR \"${CMAKE_INSTALL_DATADIR}\")
")
set(SWGL_INSTALL_LIBDIR "\${SWGL_LIBDIR}")
set(SWGL_INSTALL_VENDORDIR "\${SWGL_VENDORDIR}")
# From a vendor library to libswgl.so.0: lib/glvnd -> lib (prefix), lib/<triplet> -> lib/<triplet>/swgl.
set(SWGL_VENDOR_INSTALL_RPATH "$ORIGIN/..:$ORIGIN/swgl")
