// The GLX functions of glx.xml we do not implement, exported all the same: programs linked with
// BIND_NOW (freeglut, piglit, GLFW's dlsym of required names) must resolve every glX* they import,
// even those they never call. Each fails honestly: a NULL/None/False/0 result, or the error status
// the extension defines (GLX_BAD_VALUE, GLX_BAD_CONTEXT, ...) where it returns one, and never does
// anything. None is advertised in glXQueryExtensionsString and glXGetProcAddress returns NULL for
// all of them. glXCopyContext is GLX 1.0 core; it fails silently rather than raising BadMatch, as
// nothing of the source context could be copied into the destination.
// Left out: GLX_SGIX_dmbuffer and GLX_SGIX_video_source, whose types (DMparams, VLServer) only exist
// on IRIX, so no Linux program can import them.

#define GLX_GLXEXT_PROTOTYPES
#include <GL/glx.h>

extern "C" {

void glXCopyContext(Display*, GLXContext, GLXContext, unsigned long) {}
unsigned int glXGetGPUIDsAMD(unsigned int, unsigned int*) {
    return 0;
}
int glXGetGPUInfoAMD(unsigned int, int, GLenum, unsigned int, void*) {
    return -1;
}
unsigned int glXGetContextGPUIDAMD(GLXContext) {
    return 0;
}
GLXContext glXCreateAssociatedContextAMD(unsigned int, GLXContext) {
    return nullptr;
}
GLXContext glXCreateAssociatedContextAttribsAMD(unsigned int, GLXContext, const int*) {
    return nullptr;
}
Bool glXDeleteAssociatedContextAMD(GLXContext) {
    return False;
}
Bool glXMakeAssociatedContextCurrentAMD(GLXContext) {
    return False;
}
GLXContext glXGetCurrentAssociatedContextAMD() {
    return nullptr;
}
void glXBlitContextFramebufferAMD(GLXContext, GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLint,
                                  GLbitfield, GLenum) {}
GLXContextID glXGetContextIDEXT(const GLXContext) {
    return 0;
}
GLXContext glXImportContextEXT(Display*, GLXContextID) {
    return nullptr;
}
void glXFreeContextEXT(Display*, GLXContext) {}
void glXBindTexImageEXT(Display*, GLXDrawable, int, const int*) {}
void glXReleaseTexImageEXT(Display*, GLXDrawable, int) {}
unsigned int glXGetAGPOffsetMESA(const void*) {
    return 0;
}
void glXCopySubBufferMESA(Display*, GLXDrawable, int, int, int, int) {}
GLXPixmap glXCreateGLXPixmapMESA(Display*, XVisualInfo*, Pixmap, Colormap) {
    return 0;
}
Bool glXQueryCurrentRendererIntegerMESA(int, unsigned int*) {
    return False;
}
const char* glXQueryCurrentRendererStringMESA(int) {
    return nullptr;
}
Bool glXQueryRendererIntegerMESA(Display*, int, int, int, unsigned int*) {
    return False;
}
const char* glXQueryRendererStringMESA(Display*, int, int, int) {
    return nullptr;
}
Bool glXReleaseBuffersMESA(Display*, GLXDrawable) {
    return False;
}
GLboolean glXSet3DfxModeMESA(GLint) {
    return GL_FALSE;
}
void glXCopyBufferSubDataNV(Display*, GLXContext, GLXContext, GLenum, GLenum, GLintptr, GLintptr,
                            GLsizeiptr) {}
void glXNamedCopyBufferSubDataNV(Display*, GLXContext, GLXContext, GLuint, GLuint, GLintptr, GLintptr,
                                 GLsizeiptr) {}
void glXCopyImageSubDataNV(Display*, GLXContext, GLuint, GLenum, GLint, GLint, GLint, GLint, GLXContext,
                           GLuint, GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei) {}
Bool glXDelayBeforeSwapNV(Display*, GLXDrawable, GLfloat) {
    return False;
}
unsigned int* glXEnumerateVideoDevicesNV(Display*, int, int*) {
    return nullptr;
}
int glXBindVideoDeviceNV(Display*, unsigned int, unsigned int, const int*) {
    return GLX_BAD_VALUE;
}
Bool glXJoinSwapGroupNV(Display*, GLXDrawable, GLuint) {
    return False;
}
Bool glXBindSwapBarrierNV(Display*, GLuint, GLuint) {
    return False;
}
Bool glXQuerySwapGroupNV(Display*, GLXDrawable, GLuint*, GLuint*) {
    return False;
}
Bool glXQueryMaxSwapGroupsNV(Display*, int, GLuint*, GLuint*) {
    return False;
}
Bool glXQueryFrameCountNV(Display*, int, GLuint*) {
    return False;
}
Bool glXResetFrameCountNV(Display*, int) {
    return False;
}
int glXBindVideoCaptureDeviceNV(Display*, unsigned int, GLXVideoCaptureDeviceNV) {
    return GLX_BAD_VALUE;
}
GLXVideoCaptureDeviceNV* glXEnumerateVideoCaptureDevicesNV(Display*, int, int*) {
    return nullptr;
}
void glXLockVideoCaptureDeviceNV(Display*, GLXVideoCaptureDeviceNV) {}
int glXQueryVideoCaptureDeviceNV(Display*, GLXVideoCaptureDeviceNV, int, int*) {
    return GLX_BAD_VALUE;
}
void glXReleaseVideoCaptureDeviceNV(Display*, GLXVideoCaptureDeviceNV) {}
int glXGetVideoDeviceNV(Display*, int, int, GLXVideoDeviceNV*) {
    return GLX_BAD_VALUE;
}
int glXReleaseVideoDeviceNV(Display*, int, GLXVideoDeviceNV) {
    return GLX_BAD_VALUE;
}
int glXBindVideoImageNV(Display*, GLXVideoDeviceNV, GLXPbuffer, int) {
    return GLX_BAD_VALUE;
}
int glXReleaseVideoImageNV(Display*, GLXPbuffer) {
    return GLX_BAD_VALUE;
}
int glXSendPbufferToVideoNV(Display*, GLXPbuffer, int, unsigned long*, GLboolean) {
    return GLX_BAD_VALUE;
}
int glXGetVideoInfoNV(Display*, int, GLXVideoDeviceNV, unsigned long*, unsigned long*) {
    return GLX_BAD_VALUE;
}
Bool glXGetSyncValuesOML(Display*, GLXDrawable, int64_t*, int64_t*, int64_t*) {
    return False;
}
Bool glXGetMscRateOML(Display*, GLXDrawable, int32_t*, int32_t*) {
    return False;
}
int64_t glXSwapBuffersMscOML(Display*, GLXDrawable, int64_t, int64_t, int64_t) {
    return -1;
}
Bool glXWaitForMscOML(Display*, GLXDrawable, int64_t, int64_t, int64_t, int64_t*, int64_t*, int64_t*) {
    return False;
}
Bool glXWaitForSbcOML(Display*, GLXDrawable, int64_t, int64_t*, int64_t*, int64_t*) {
    return False;
}
void glXCushionSGI(Display*, Window, float) {}
int glXGetVideoSyncSGI(unsigned int*) {
    return GLX_BAD_CONTEXT;
}
int glXWaitVideoSyncSGI(int, int, unsigned int*) {
    return GLX_BAD_CONTEXT;
}
GLXHyperpipeNetworkSGIX* glXQueryHyperpipeNetworkSGIX(Display*, int*) {
    return nullptr;
}
int glXHyperpipeConfigSGIX(Display*, int, int, GLXHyperpipeConfigSGIX*, int*) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
GLXHyperpipeConfigSGIX* glXQueryHyperpipeConfigSGIX(Display*, int, int*) {
    return nullptr;
}
int glXDestroyHyperpipeConfigSGIX(Display*, int) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
int glXBindHyperpipeSGIX(Display*, int) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
int glXQueryHyperpipeBestAttribSGIX(Display*, int, int, int, void*, void*) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
int glXHyperpipeAttribSGIX(Display*, int, int, int, void*) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
int glXQueryHyperpipeAttribSGIX(Display*, int, int, int, void*) {
    return GLX_BAD_HYPERPIPE_CONFIG_SGIX;
}
GLXPbufferSGIX glXCreateGLXPbufferSGIX(Display*, GLXFBConfigSGIX, unsigned int, unsigned int, int*) {
    return 0;
}
void glXDestroyGLXPbufferSGIX(Display*, GLXPbufferSGIX) {}
void glXQueryGLXPbufferSGIX(Display*, GLXPbufferSGIX, int, unsigned int*) {}
void glXSelectEventSGIX(Display*, GLXDrawable, unsigned long) {}
void glXGetSelectedEventSGIX(Display*, GLXDrawable, unsigned long*) {}
void glXBindSwapBarrierSGIX(Display*, GLXDrawable, int) {}
Bool glXQueryMaxSwapBarriersSGIX(Display*, int, int*) {
    return False;
}
void glXJoinSwapGroupSGIX(Display*, GLXDrawable, GLXDrawable) {}
int glXBindChannelToWindowSGIX(Display*, int, int, Window) {
    return GLX_BAD_VALUE;
}
int glXChannelRectSGIX(Display*, int, int, int, int, int, int) {
    return GLX_BAD_VALUE;
}
int glXQueryChannelRectSGIX(Display*, int, int, int*, int*, int*, int*) {
    return GLX_BAD_VALUE;
}
int glXQueryChannelDeltasSGIX(Display*, int, int, int*, int*, int*, int*) {
    return GLX_BAD_VALUE;
}
int glXChannelRectSyncSGIX(Display*, int, int, GLenum) {
    return GLX_BAD_VALUE;
}
Status glXGetTransparentIndexSUN(Display*, Window, Window, unsigned long*) {
    return 0;
} // 0: no transparent index

// Functions glx.xml does not list but Mesa's libGL (and so glvnd's libGL.so.1) exports
// (src/platform/sonames/libGL.so.1.symbols); the signatures are those of Mesa's glx.h and
// GL_NV_vertex_array_range. No header of ours declares them, so each states its export itself.
__attribute__((visibility("default"))) const char* glXGetScreenDriver(Display*, int) {
    return nullptr; // no DRI driver behind this screen
}
__attribute__((visibility("default"))) const char* glXGetDriverConfig(const char*) {
    return nullptr;
}
__attribute__((visibility("default"))) int glXGetRefreshRateSGI(unsigned int*) {
    return GLX_BAD_CONTEXT; // the rate is left unwritten
}
__attribute__((visibility("default"))) void* glXAllocateMemoryNV(GLsizei, GLfloat, GLfloat, GLfloat) {
    return nullptr; // the extension's answer when no such memory can be given
}
__attribute__((visibility("default"))) void glXFreeMemoryNV(GLvoid*) {}

} // extern "C"
