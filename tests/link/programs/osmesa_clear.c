/* Linked with -lOSMesa (or pkg-config osmesa gl): clears a 16x16 OSMesa buffer green and prints the
 * renderer and the first pixel. Exit 0 when the pixel is green. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

int main(void) {
    static unsigned char pixels[16 * 16 * 4];
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!context || !OSMesaMakeCurrent(context, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
        return 2;
    }
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("renderer: %s\npixel: %u %u %u %u\n", (const char*)glGetString(GL_RENDERER), pixels[0], pixels[1],
           pixels[2], pixels[3]);
    OSMesaDestroyContext(context);
    return pixels[0] == 0 && pixels[1] == 255 && pixels[2] == 0 ? 0 : 1;
}
