#pragma once
// The strings eglQueryString returns (EGL 1.5 section 3.3). Extensions are listed only where every
// entry point and attribute they define works.

namespace swgl::platform::egl {

inline constexpr const char* kVendor = "swgl";
inline constexpr const char* kVersion = "1.5 swgl";
inline constexpr const char* kClientApis = "OpenGL";
// Asked with EGL_NO_DISPLAY: what the library offers before any display exists (EGL_EXT_client_extensions).
inline constexpr const char* kClientExtensions =
    "EGL_EXT_client_extensions EGL_EXT_platform_base EGL_EXT_platform_x11 EGL_KHR_platform_x11 "
    "EGL_KHR_client_get_all_proc_addresses";
inline constexpr const char* kDisplayExtensions = "EGL_KHR_create_context EGL_KHR_get_all_proc_addresses";

} // namespace swgl::platform::egl
