# glvnd vendor libraries: libGLX_swgl.so.0 and libEGL_swgl.so.0 (+ its vendor JSON), so that the system's
# glvnd dispatchers (libGL.so.1, libGLX.so.0, libOpenGL.so.0, libEGL.so.1) can render on us. They hold no
# GL or window-system code: each links the core libswgl.so.0 and hands its functions to glvnd.
# Built only where glvnd's vendor ABI headers are (Debian: libglvnd-core-dev).
find_path(SWGL_GLVND_INCLUDE glvnd/libglxabi.h)
if(NOT SWGL_GLVND_INCLUDE)
  message(STATUS "glvnd vendor ABI headers (libglvnd-core-dev) not found: glvnd vendor libraries skipped")
  return()
endif()

# Not build/lib: LD_LIBRARY_PATH=build/lib would put our own libGL.so.1 ahead of glvnd's.
set(SWGL_GLVND_DIR ${SWGL_LIB_DIR}/glvnd CACHE INTERNAL "Build folder of the glvnd vendor libraries")
set(SWGL_EGL_VENDOR_JSON ${SWGL_GLVND_DIR}/swgl_egl_vendor.json CACHE INTERNAL "Build tree EGL vendor file")

add_library(swgl_glvnd_core STATIC core_symbols.cpp)
target_compile_definitions(swgl_glvnd_core PRIVATE SWGL_CORE_SONAME="$<TARGET_SONAME_FILE_NAME:swgl>")
target_include_directories(swgl_glvnd_core PUBLIC ${SWGL_GLVND_INCLUDE})
target_link_libraries(swgl_glvnd_core PUBLIC ${CMAKE_DL_LIBS})

function(swgl_glvnd_vendor target output)
  add_library(${target} SHARED ${ARGN})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${output} SOVERSION 0
    LIBRARY_OUTPUT_DIRECTORY ${SWGL_GLVND_DIR}
    BUILD_RPATH "$ORIGIN/.." INSTALL_RPATH "${SWGL_VENDOR_INSTALL_RPATH}")
  # Nothing in the vendor references the core by symbol (core_symbols.h says why), so --no-as-needed
  # keeps the NEEDED entry that loads it.
  target_link_options(${target} PRIVATE -Wl,--no-as-needed -Wl,--no-undefined)
  target_link_libraries(${target} PRIVATE swgl_glvnd_core swgl X11::X11)
  install(TARGETS ${target} LIBRARY DESTINATION "${SWGL_INSTALL_VENDORDIR}" NAMELINK_SKIP)
endfunction()
swgl_glvnd_vendor(swgl_glx_vendor GLX_swgl glx_vendor.cpp glx_dispatch.cpp)
swgl_glvnd_vendor(swgl_egl_vendor EGL_swgl egl_vendor.cpp)

# glvnd's EGL vendor file (format 1.0.0), from one template: the build tree's names the built library by
# its absolute path.
set(swgl_egl_json_template ${CMAKE_CURRENT_BINARY_DIR}/egl_vendor.json.in)
file(WRITE ${swgl_egl_json_template}
  "{\n    \"file_format_version\" : \"1.0.0\",\n    \"ICD\" : {\n        \"library_path\" : \"@path@\"\n    }\n}\n")
file(READ ${swgl_egl_json_template} swgl_egl_json_text)
string(REPLACE "@path@" "$<TARGET_FILE_DIR:swgl_egl_vendor>/$<TARGET_SONAME_FILE_NAME:swgl_egl_vendor>"
  swgl_build_json_text "${swgl_egl_json_text}")
file(GENERATE OUTPUT ${SWGL_EGL_VENDOR_JSON} CONTENT "${swgl_build_json_text}")

# The installed file names the installed library under the prefix given at install time (cmake --install
# --prefix), and is written under DESTDIR where one is set (cpack): never a build path.
install(CODE "
  set(vendor_dir \"${SWGL_INSTALL_VENDORDIR}\")
  if(NOT IS_ABSOLUTE \"\${vendor_dir}\")
    set(vendor_dir \"\${CMAKE_INSTALL_PREFIX}/\${vendor_dir}\")
  endif()
  file(READ \"${swgl_egl_json_template}\" json_text)
  string(REPLACE \"@path@\" \"\${vendor_dir}/$<TARGET_SONAME_FILE_NAME:swgl_egl_vendor>\" json_text \"\${json_text}\")
  set(json_file \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${SWGL_DATADIR}/glvnd/egl_vendor.d/50_swgl.json\")
  message(STATUS \"Installing: \${json_file}\")
  file(WRITE \"\${json_file}\" \"\${json_text}\")
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${json_file}\")
")
