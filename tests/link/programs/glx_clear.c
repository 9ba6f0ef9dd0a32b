/* Linked with -lGL, or -lOpenGL -lGLX: a GLX window on $DISPLAY cleared green, read back. Prints the
 * renderer and the pixel; exit 0 when it is green. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <stdio.h>

int main(void) {
    Display* display = XOpenDisplay(NULL);
    int attributes[] = {GLX_RGBA, GLX_RED_SIZE,     8,   GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE,
                        8,        GLX_DOUBLEBUFFER, None};
    XVisualInfo* visual = display ? glXChooseVisual(display, DefaultScreen(display), attributes) : NULL;
    if (!visual) {
        return 2;
    }
    XSetWindowAttributes window_attributes = {0};
    window_attributes.colormap =
        XCreateColormap(display, RootWindow(display, visual->screen), visual->visual, AllocNone);
    Window window = XCreateWindow(display, RootWindow(display, visual->screen), 0, 0, 32, 32, 0,
                                  visual->depth, InputOutput, visual->visual, CWColormap, &window_attributes);
    GLXContext context = glXCreateContext(display, visual, NULL, True);
    if (!context || !glXMakeCurrent(display, window, context)) {
        return 3;
    }
    unsigned char pixel[4] = {0};
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glXSwapBuffers(display, window);
    printf("renderer: %s\npixel: %u %u %u %u\n", (const char*)glGetString(GL_RENDERER), pixel[0], pixel[1],
           pixel[2], pixel[3]);
    glXMakeCurrent(display, None, NULL);
    glXDestroyContext(display, context);
    XCloseDisplay(display);
    return pixel[0] == 0 && pixel[1] == 255 && pixel[2] == 0 ? 0 : 1;
}
