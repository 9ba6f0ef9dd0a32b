// GLX drawables (GLX 1.4 sections 3.3.4-3.3.6, 3.3.10): GLX windows, pixmaps and pbuffers, their
// queries, and glXSwapBuffers.

#include "context/out_of_memory.h"
#include "platform/glx/glx_strings.h"
#include "platform/glx/registry.h"
#include "platform/glx/x_protocol.h"

#include <GL/glx.h>

#include <algorithm>

using namespace swgl::platform::glx;

namespace {

using Lock = std::lock_guard<std::recursive_mutex>;

constexpr int kMaxPbufferSide = 16384;

bool hasGlxWindow(Display* display, Window window) {
    for (const auto& [id, drawable] : Registry::instance().display(display).drawables)
        if (drawable->kind == DrawableKind::GlxWindow && drawable->xDrawable == window) return true;
    return false;
}

GLXPixmap createPixmapDrawable(Display* display, const Config* config, Pixmap pixmap, Visual* visual,
                               unsigned char request) {
    Window root;
    int x, y;
    unsigned int width, height, border, depth;
    if (!config) {
        sendXError(display, BadMatch, request, pixmap);
        return None;
    }
    if (!XGetGeometry(display, pixmap, &root, &x, &y, &width, &height, &border, &depth)) return None;
    const XID id = allocateXid(display);
    Registry::instance().addDrawable(std::make_unique<DrawableRecord>(
        display, id, pixmap, DrawableKind::Pixmap, config, visual, static_cast<int>(depth)));
    return id;
}

void destroyDrawableOfKind(Display* display, GLXDrawable id, DrawableKind kind) {
    DrawableRecord* drawable = Registry::instance().findDrawable(display, id);
    if (drawable && drawable->kind == kind) Registry::instance().destroyDrawable(*drawable);
}

struct PbufferRequest {
    int width = 0, height = 0;
    bool largest = false, preserved = true;
};

PbufferRequest parsePbufferAttributes(const int* attribList) {
    PbufferRequest request;
    for (const int* attrib = attribList; attrib && attrib[0] != None; attrib += 2) {
        switch (attrib[0]) {
        case GLX_PBUFFER_WIDTH:
            request.width = attrib[1];
            break;
        case GLX_PBUFFER_HEIGHT:
            request.height = attrib[1];
            break;
        case GLX_LARGEST_PBUFFER:
            request.largest = attrib[1] != 0;
            break;
        case GLX_PRESERVED_CONTENTS:
            request.preserved = attrib[1] != 0;
            break;
        default:
            break;
        }
    }
    return request;
}

// GLX_WIDTH / GLX_HEIGHT of a drawable that no context has bound yet: the X drawable's size.
void xDrawableSize(const DrawableRecord& drawable, unsigned int* width, unsigned int* height) {
    Window root;
    int x, y;
    unsigned int border, depth;
    *width = *height = 0;
    XGetGeometry(drawable.display, drawable.xDrawable, &root, &x, &y, width, height, &border, &depth);
}

} // namespace

extern "C" {

void glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
    Lock lock(Registry::instance().mutex);
    swapBuffers(dpy, drawable);
}

GLXWindow glXCreateWindow(Display* dpy, GLXFBConfig config, Window win, const int*) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    if (!checked) {
        sendXError(dpy, BadMatch, kGlxCreateWindow, win);
        return None;
    }
    if (hasGlxWindow(dpy, win)) { // GLX 1.4 section 3.3.4: one GLX window per X window
        sendXError(dpy, BadAlloc, kGlxCreateWindow, win);
        return None;
    }
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(dpy, win, &attributes)) return None;
    const XID id = allocateXid(dpy);
    Registry::instance().addDrawable(std::make_unique<DrawableRecord>(
        dpy, id, win, DrawableKind::GlxWindow, checked, attributes.visual, attributes.depth));
    return id;
}

void glXDestroyWindow(Display* dpy, GLXWindow win) {
    Lock lock(Registry::instance().mutex);
    destroyDrawableOfKind(dpy, win, DrawableKind::GlxWindow);
}

GLXPixmap glXCreatePixmap(Display* dpy, GLXFBConfig config, Pixmap pixmap, const int*) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    return createPixmapDrawable(dpy, checked, pixmap, checked ? checked->visual : nullptr,
                                kGlxCreateGlxPixmap);
}

void glXDestroyPixmap(Display* dpy, GLXPixmap pixmap) {
    Lock lock(Registry::instance().mutex);
    destroyDrawableOfKind(dpy, pixmap, DrawableKind::Pixmap);
}

GLXPixmap glXCreateGLXPixmap(Display* dpy, XVisualInfo* visual, Pixmap pixmap) {
    Lock lock(Registry::instance().mutex);
    const Config* config = Registry::instance().configForVisual(dpy, visual);
    return createPixmapDrawable(dpy, config, pixmap, visual ? visual->visual : nullptr, kGlxCreateGlxPixmap);
}

void glXDestroyGLXPixmap(Display* dpy, GLXPixmap pixmap) {
    glXDestroyPixmap(dpy, pixmap);
}

GLXPbuffer glXCreatePbuffer(Display* dpy, GLXFBConfig config, const int* attribList) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    if (!checked) {
        sendXError(dpy, BadMatch, kGlxCreatePbuffer, 0);
        return None;
    }
    PbufferRequest request = parsePbufferAttributes(attribList);
    if (request.largest) {
        request.width = std::min(request.width, kMaxPbufferSide);
        request.height = std::min(request.height, kMaxPbufferSide);
    }
    if (request.width < 0 || request.height < 0 || request.width > kMaxPbufferSide ||
        request.height > kMaxPbufferSide) {
        sendXError(dpy, BadAlloc, kGlxCreatePbuffer, 0);
        return None;
    }
    const XID id = allocateXid(dpy);
    // The storage is made before the pbuffer is registered: refused memory is GLX's BadAlloc.
    std::unique_ptr<DrawableRecord> pbuffer;
    const bool stored = swgl::context::completesWithinMemory([&] {
        pbuffer = std::make_unique<DrawableRecord>(dpy, id, None, DrawableKind::Pbuffer, checked, nullptr, 0);
        // A 0 x 0 pbuffer is legal GLX; ours holds one pixel so that a bound context has a surface.
        pbuffer->makePbufferStorage(std::max(request.width, 1), std::max(request.height, 1));
    });
    if (!stored) {
        sendXError(dpy, BadAlloc, kGlxCreatePbuffer, 0);
        return None;
    }
    Registry::instance().addDrawable(std::move(pbuffer));
    return id;
}

void glXDestroyPbuffer(Display* dpy, GLXPbuffer pbuf) {
    Lock lock(Registry::instance().mutex);
    destroyDrawableOfKind(dpy, pbuf, DrawableKind::Pbuffer);
}

void glXQueryDrawable(Display* dpy, GLXDrawable draw, int attribute, unsigned int* value) {
    Lock lock(Registry::instance().mutex);
    DrawableRecord* drawable = Registry::instance().findDrawable(dpy, draw);
    if (!drawable || !value) return;
    unsigned int width = drawable->width(), height = drawable->height();
    if (!drawable->framebuffer()) xDrawableSize(*drawable, &width, &height);
    switch (attribute) {
    case GLX_WIDTH:
        *value = width;
        return;
    case GLX_HEIGHT:
        *value = height;
        return;
    case GLX_PRESERVED_CONTENTS:
        *value = True;
        return;
    case GLX_LARGEST_PBUFFER:
        *value = False;
        return;
    case GLX_FBCONFIG_ID:
        *value = static_cast<unsigned int>(drawable->config->id);
        return;
    case GLX_SWAP_INTERVAL_EXT:
        *value = static_cast<unsigned int>(drawable->swapInterval);
        return;
    case GLX_MAX_SWAP_INTERVAL_EXT:
        *value = 1;
        return;
    default:
        return;
    }
}

void glXSelectEvent(Display* dpy, GLXDrawable draw, unsigned long eventMask) {
    Lock lock(Registry::instance().mutex);
    // Recorded for glXGetSelectedEvent; we never clobber a pbuffer, so no event is ever sent.
    if (DrawableRecord* drawable = Registry::instance().findDrawable(dpy, draw))
        drawable->eventMask = eventMask;
}

void glXGetSelectedEvent(Display* dpy, GLXDrawable draw, unsigned long* eventMask) {
    Lock lock(Registry::instance().mutex);
    DrawableRecord* drawable = Registry::instance().findDrawable(dpy, draw);
    if (eventMask) *eventMask = drawable ? drawable->eventMask : 0;
}

} // extern "C"
