"""Draws a lit GLU sphere with PyOpenGL into a 64x64 pbuffer and writes its RGBA bytes to a file.

Usage: pyopengl_sphere.py glx|egl|osmesa OUTPUT (osmesa: a 64x64 OSMesa buffer). PYOPENGL_PLATFORM must name the same platform; the environment
decides which library renders (glvnd's vendor selection, or LD_LIBRARY_PATH). Prints GL_VENDOR and
GL_RENDERER on the first line so that the caller can tell who drew.
"""

import ctypes
import sys

SIZE = 64


def glx_red_bits(GLX, display, config):
    value = ctypes.c_int()
    GLX.glXGetFBConfigAttrib(display, config, GLX.GLX_RED_SIZE, ctypes.byref(value))
    return value.value


def glx_context():
    from OpenGL import GLX

    xlib = ctypes.CDLL("libX11.so.6")
    xlib.XOpenDisplay.restype = ctypes.POINTER(GLX.Display)
    xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
    display = xlib.XOpenDisplay(None)
    if not display:
        sys.exit("cannot open the X display")
    attributes = [GLX.GLX_RED_SIZE, 8, GLX.GLX_GREEN_SIZE, 8, GLX.GLX_BLUE_SIZE, 8, GLX.GLX_DEPTH_SIZE, 24,
                  GLX.GLX_DRAWABLE_TYPE, GLX.GLX_PBUFFER_BIT, 0]
    count = ctypes.c_int()
    configs = GLX.glXChooseFBConfig(display, 0, (ctypes.c_int * len(attributes))(*attributes), ctypes.byref(count))
    # GLX sorts deeper colour first: Mesa offers 10-bit configs, whose rounding differs from 8-bit ones.
    config = next((configs[i] for i in range(count.value) if glx_red_bits(GLX, display, configs[i]) == 8), None)
    if config is None:
        sys.exit("glXChooseFBConfig found no 8-bit pbuffer config")
    pbuffer_attributes = [GLX.GLX_PBUFFER_WIDTH, SIZE, GLX.GLX_PBUFFER_HEIGHT, SIZE, 0]
    pbuffer = GLX.glXCreatePbuffer(display, config, (ctypes.c_int * 5)(*pbuffer_attributes))
    context = GLX.glXCreateNewContext(display, config, GLX.GLX_RGBA_TYPE, None, True)
    if not pbuffer or not context or not GLX.glXMakeContextCurrent(display, pbuffer, pbuffer, context):
        sys.exit("GLX pbuffer context failed")


def egl_context():
    from OpenGL import EGL

    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.byref(major), ctypes.byref(minor)):
        sys.exit("eglInitialize failed")
    attributes = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                  EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
                  EGL.EGL_NONE]
    config, count = EGL.EGLConfig(), EGL.EGLint()
    EGL.eglChooseConfig(display, (EGL.EGLint * len(attributes))(*attributes), ctypes.byref(config), 1,
                        ctypes.byref(count))
    if count.value < 1:
        sys.exit("eglChooseConfig found no pbuffer config")
    surface = EGL.eglCreatePbufferSurface(display, config, (EGL.EGLint * 5)(EGL.EGL_WIDTH, SIZE, EGL.EGL_HEIGHT,
                                                                            SIZE, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)
    if not surface or not context or not EGL.eglMakeCurrent(display, surface, surface, context):
        sys.exit("EGL pbuffer context failed")


def osmesa_context():
    from OpenGL import GL, arrays, osmesa

    global osmesa_buffer  # the context renders into it until the process ends
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    osmesa_buffer = arrays.GLubyteArray.zeros((SIZE, SIZE, 4))
    if not context or not osmesa.OSMesaMakeCurrent(context, osmesa_buffer, GL.GL_UNSIGNED_BYTE, SIZE, SIZE):
        sys.exit("OSMesa context failed")


def draw_sphere():
    from OpenGL import GL, GLU

    GL.glViewport(0, 0, SIZE, SIZE)
    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 32.0)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, 1.0, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    quadric = GLU.gluNewQuadric()
    GLU.gluSphere(quadric, 1.0, 24, 16)
    GLU.gluDeleteQuadric(quadric)
    GL.glFinish()
    return GL.glReadPixels(0, 0, SIZE, SIZE, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)


def main():
    platform, output = sys.argv[1], sys.argv[2]
    {"glx": glx_context, "egl": egl_context, "osmesa": osmesa_context}[platform]()
    from OpenGL import GL

    print(GL.glGetString(GL.GL_VENDOR).decode(), "|", GL.glGetString(GL.GL_RENDERER).decode(), flush=True)
    with open(output, "wb") as out:
        out.write(bytes(draw_sphere()))


if __name__ == "__main__":
    main()
