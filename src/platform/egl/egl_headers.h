#pragma once
// The system's EGL headers (libegl-dev; Debian 12's khronos-api has no egl.xml to generate ours from),
// with the entry points declared as exported: the library is built with hidden visibility, and a
// hidden symbol cannot be made global by the version script. khrplatform.h marks them so only on Android.

#define EGLAPI __attribute__((visibility("default")))
#define EGL_EGLEXT_PROTOTYPES // the *EXT entry points we define get the same declarations
#include <EGL/egl.h>
#include <EGL/eglext.h>
