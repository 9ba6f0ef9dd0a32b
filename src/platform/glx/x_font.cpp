// glXUseXFont (GLX 1.4 section 3.5): one display list per glyph of an X font. Those lists should hold
// glBitmap calls of the glyphs, but swgl has no glBitmap yet: the lists are created empty (so that
// glCallLists on them is valid and draws nothing). When glBitmap exists this is where to rasterise
// the glyphs (XGetFontProperty + XDrawString into a 1-bit pixmap, as GLX's fonts need).

#include "context/current.h"
#include "platform/glx/glx_context.h"

#include <GL/gl.h>
#include <GL/glx.h>

extern "C" void glXUseXFont(Font, int first, int count, int listBase) {
    if (!swgl::platform::glx::currentBinding().context || count <= 0) return;
    for (int glyph = 0; glyph < count; ++glyph) {
        glNewList(static_cast<GLuint>(listBase + glyph), GL_COMPILE);
        glEndList();
    }
    (void)first; // which glyphs, once the lists hold them
}
