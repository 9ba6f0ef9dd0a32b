#pragma once
// The strings GLX reports. We are client and "server" at once: rendering never reaches the X server's
// GLX extension (it may not have one), so glXQueryServerString answers the same as the client side.

namespace swgl::platform::glx {

inline constexpr const char* kGlxVendor = "swgl";
inline constexpr const char* kGlxVersion = "1.4";
// Only what we implement. GLX_ARB_create_context(_profile) gives compatibility contexts up to 1.5;
// the swap controls are accepted and ignored (no vertical blank to wait for in software).
inline constexpr const char* kGlxExtensions =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address "
    "GLX_EXT_swap_control GLX_EXT_visual_info GLX_EXT_visual_rating GLX_MESA_swap_control "
    "GLX_SGI_make_current_read GLX_SGI_swap_control GLX_SGIX_fbconfig";

inline constexpr int kGlxMajorVersion = 1;
inline constexpr int kGlxMinorVersion = 4;

} // namespace swgl::platform::glx
