/* Linked with -lEGL alone: a 16x16 EGL pbuffer on $DISPLAY with an OpenGL context, cleared green; GL
 * functions come from eglGetProcAddress. Prints the renderer and the pixel; exit 0 when it is green. */
#include <EGL/egl.h>
#include <GL/gl.h>
#include <stdio.h>

typedef void (*ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (*Clear)(GLbitfield);
typedef void (*ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*);
typedef const GLubyte* (*GetString)(GLenum);

int main(void) {
    EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_NONE};
    EGLint surface_attributes[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglInitialize(display, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API) ||
        !eglChooseConfig(display, config_attributes, &config, 1, &count) || count < 1) {
        return 2;
    }
    EGLSurface surface = eglCreatePbufferSurface(display, config, surface_attributes);
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, NULL);
    if (!eglMakeCurrent(display, surface, surface, context)) {
        return 3;
    }
    unsigned char pixel[4] = {0};
    ((ClearColor)eglGetProcAddress("glClearColor"))(0.0f, 1.0f, 0.0f, 1.0f);
    ((Clear)eglGetProcAddress("glClear"))(GL_COLOR_BUFFER_BIT);
    ((ReadPixels)eglGetProcAddress("glReadPixels"))(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    printf("renderer: %s\npixel: %u %u %u %u\n",
           (const char*)((GetString)eglGetProcAddress("glGetString"))(GL_RENDERER), pixel[0], pixel[1],
           pixel[2], pixel[3]);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglTerminate(display);
    return pixel[0] == 0 && pixel[1] == 255 && pixel[2] == 0 ? 0 : 1;
}
