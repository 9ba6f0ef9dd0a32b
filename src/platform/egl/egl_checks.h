#pragma once
// The handle checks every entry point starts with (EGL 1.5 section 3.1): each records the error EGL
// names for a bad handle and returns nullptr, so that an entry point reads
// `if (!record) return EGL_FALSE;`. The caller holds the registry mutex.

#include "context/out_of_memory.h"
#include "platform/egl/egl_display.h"
#include "platform/egl/egl_thread.h"

namespace swgl::platform::egl {

using Lock = std::lock_guard<std::recursive_mutex>;

inline DisplayRecord* checkDisplay(EGLDisplay handle) {
    DisplayRecord* record = Registry::instance().findDisplay(handle);
    return record ? record : fail(EGL_BAD_DISPLAY, nullptr);
}

inline DisplayRecord* checkInitialized(EGLDisplay handle) {
    DisplayRecord* record = checkDisplay(handle);
    if (record && !record->initialized) return fail(EGL_NOT_INITIALIZED, nullptr);
    return record;
}

inline const Config* checkConfig(const DisplayRecord& record, EGLConfig handle) {
    const Config* config = record.findConfig(handle);
    return config ? config : fail(EGL_BAD_CONFIG, nullptr);
}

inline Surface* checkSurface(const DisplayRecord& record, EGLSurface handle) {
    Surface* surface = record.findSurface(handle);
    return surface ? surface : fail(EGL_BAD_SURFACE, nullptr);
}

inline Context* checkContext(const DisplayRecord& record, EGLContext handle) {
    Context* context = record.findContext(handle);
    return context ? context : fail(EGL_BAD_CONTEXT, nullptr);
}

// Runs an entry point's work that allocates (contexts, surfaces, framebuffers): memory refused is
// EGL_BAD_ALLOC and `failed` (out_of_memory.h); the work makes what it needs before it changes state.
template <class Result, class Body> Result unlessOutOfMemory(Result failed, Body&& body) {
    Result result = failed;
    if (!context::completesWithinMemory([&] { result = body(); })) return fail(EGL_BAD_ALLOC, failed);
    return result;
}

} // namespace swgl::platform::egl
