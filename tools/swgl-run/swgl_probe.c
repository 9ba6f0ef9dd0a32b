/* swgl-run --info: loads the sonames a program would load under swgl-run's environment, says which
 * file each one is and which library defines its functions, and renders one OSMesa frame to report
 * GL_VENDOR, GL_RENDERER and GL_VERSION. Exits 1 if any of it fails. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stdio.h>
#include <string.h>

#include <GL/osmesa.h>

static const char* const kSonames[] = {"libOSMesa.so.8", "libGL.so.1", "libOpenGL.so.0", "libGLX.so.0",
                                       "libEGL.so.1"};

/* Prints "soname: file (functions from file)"; returns 0 when it loads. */
static int describe(const char* soname, const char* probe_function, void** handle_out) {
    void* handle = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        printf("%-16s not found: %s\n", soname, dlerror());
        return 1;
    }
    struct link_map* map = NULL;
    Dl_info defining;
    void* function = dlsym(handle, probe_function);
    int ok = dlinfo(handle, RTLD_DI_LINKMAP, &map) == 0 && function && dladdr(function, &defining);
    printf("%-16s %s (%s from %s)\n", soname, ok ? map->l_name : "?", probe_function,
           ok ? defining.dli_fname : "nowhere");
    *handle_out = handle;
    return ok ? 0 : 1;
}

typedef OSMesaContext (*CreateContext)(GLenum, GLint, GLint, GLint, OSMesaContext);
typedef GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
typedef void (*DestroyContext)(OSMesaContext);
typedef const GLubyte* (*GetString)(GLenum);

/* One 1x1 OSMesa frame, then the strings of its context. */
static int report_version(void* osmesa) {
    CreateContext create = (CreateContext)dlsym(osmesa, "OSMesaCreateContextExt");
    MakeCurrent make_current = (MakeCurrent)dlsym(osmesa, "OSMesaMakeCurrent");
    DestroyContext destroy = (DestroyContext)dlsym(osmesa, "OSMesaDestroyContext");
    GetString get_string = (GetString)dlsym(osmesa, "glGetString");
    unsigned char pixel[4];
    OSMesaContext context = create ? create(OSMESA_RGBA, 16, 0, 0, NULL) : NULL;
    if (!context || !make_current || !get_string || !make_current(context, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        printf("no OSMesa context could be made current\n");
        return 1;
    }
    printf("GL_VENDOR        %s\nGL_RENDERER      %s\nGL_VERSION       %s\n", get_string(GL_VENDOR),
           get_string(GL_RENDERER), get_string(GL_VERSION));
    destroy(context);
    return 0;
}

int main(void) {
    int failures = 0;
    void* handles[sizeof kSonames / sizeof kSonames[0]] = {0};
    for (size_t i = 0; i < sizeof kSonames / sizeof kSonames[0]; ++i) {
        const char* probe_function = strcmp(kSonames[i], "libEGL.so.1") == 0   ? "eglGetDisplay"
                                     : strcmp(kSonames[i], "libGLX.so.0") == 0 ? "glXChooseVisual"
                                                                               : "glGetString";
        failures += describe(kSonames[i], probe_function, &handles[i]);
    }
    if (handles[0]) {
        failures += report_version(handles[0]);
    }
    return failures ? 1 : 0;
}
