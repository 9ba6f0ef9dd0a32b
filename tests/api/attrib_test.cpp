// glPushAttrib / glPopAttrib and the client pair through the exported API (GL 1.5 section 6.1.14):
// each attribute group round-trips, other groups are left alone, the stacks overflow and underflow
// at Mesa's depth of 16, and the server pair is compiled into display lists.
#include "gl_context_fixture.h"

#include <GL/glext.h>

namespace swgl::test {
namespace {

using AttribTest = GlContextTest;

GLint getInteger(GLenum pname) {
    GLint value = -1;
    glGetIntegerv(pname, &value);
    return value;
}

GLfloat getFloat(GLenum pname) {
    GLfloat value = -1;
    glGetFloatv(pname, &value);
    return value;
}

// One attribute group: a state it covers, how to change it, and how to read it back.
struct GroupCase {
    const char* name;
    GLbitfield bit;
    void (*change)();
    double (*read)();
    GLbitfield alsoSavedBy = 0; // other bits that cover the same state (an enable's own group)
};

const GroupCase kGroups[] = {
    {"current", GL_CURRENT_BIT, [] { glColor4f(0.25f, 0.5f, 0.75f, 1); },
     [] {
         GLfloat c[4];
         glGetFloatv(GL_CURRENT_COLOR, c);
         return double(c[0]);
     }},
    {"point", GL_POINT_BIT, [] { glPointSize(4); }, [] { return double(getFloat(GL_POINT_SIZE)); }},
    {"line", GL_LINE_BIT, [] { glLineStipple(3, 0x0F0F); },
     [] { return double(getInteger(GL_LINE_STIPPLE_PATTERN)); }},
    {"line width", GL_LINE_BIT, [] { glLineWidth(3); }, [] { return double(getFloat(GL_LINE_WIDTH)); }},
    {"polygon", GL_POLYGON_BIT, [] { glPolygonOffset(2, 3); },
     [] { return double(getFloat(GL_POLYGON_OFFSET_UNITS)); }},
    {"polygon mode", GL_POLYGON_BIT, [] { glPolygonMode(GL_FRONT, GL_LINE); },
     [] {
         GLint m[2];
         glGetIntegerv(GL_POLYGON_MODE, m);
         return double(m[0]);
     }},
    {"lighting", GL_LIGHTING_BIT, [] { glShadeModel(GL_FLAT); },
     [] { return double(getInteger(GL_SHADE_MODEL)); }},
    {"light", GL_LIGHTING_BIT,
     [] {
         const GLfloat d[4] = {0.5f, 0, 0, 1};
         glLightfv(GL_LIGHT0, GL_DIFFUSE, d);
     },
     [] {
         GLfloat d[4];
         glGetLightfv(GL_LIGHT0, GL_DIFFUSE, d);
         return double(d[1]);
     }},
    {"fog", GL_FOG_BIT, [] { glFogf(GL_FOG_DENSITY, 0.25f); },
     [] { return double(getFloat(GL_FOG_DENSITY)); }},
    {"depth", GL_DEPTH_BUFFER_BIT, [] { glDepthFunc(GL_GEQUAL); },
     [] { return double(getInteger(GL_DEPTH_FUNC)); }},
    {"stencil", GL_STENCIL_BUFFER_BIT, [] { glStencilFunc(GL_EQUAL, 3, 0x0F); },
     [] { return double(getInteger(GL_STENCIL_FUNC)); }},
    {"viewport", GL_VIEWPORT_BIT, [] { glViewport(1, 2, 3, 4); },
     [] {
         GLint v[4];
         glGetIntegerv(GL_VIEWPORT, v);
         return double(v[2]);
     }},
    {"depth range", GL_VIEWPORT_BIT, [] { glDepthRange(0.25, 0.5); },
     [] {
         GLfloat r[2];
         glGetFloatv(GL_DEPTH_RANGE, r);
         return double(r[0]);
     }},
    {"transform", GL_TRANSFORM_BIT, [] { glMatrixMode(GL_PROJECTION); },
     [] { return double(getInteger(GL_MATRIX_MODE)); }},
    {"clip plane", GL_TRANSFORM_BIT,
     [] {
         const GLdouble p[4] = {1, 2, 3, 4};
         glClipPlane(GL_CLIP_PLANE0, p);
     },
     [] {
         GLdouble p[4];
         glGetClipPlane(GL_CLIP_PLANE0, p);
         return p[3];
     }},
    {"enable", GL_ENABLE_BIT, [] { glEnable(GL_CULL_FACE); },
     [] { return double(glIsEnabled(GL_CULL_FACE)); }, GL_POLYGON_BIT},
    {"enable light", GL_ENABLE_BIT, [] { glEnable(GL_LIGHT3); },
     [] { return double(glIsEnabled(GL_LIGHT3)); }, GL_LIGHTING_BIT},
    {"color buffer", GL_COLOR_BUFFER_BIT, [] { glBlendFunc(GL_SRC_ALPHA, GL_ONE); },
     [] { return double(getInteger(GL_BLEND_SRC)); }},
    {"clear color", GL_COLOR_BUFFER_BIT, [] { glClearColor(0.5f, 0, 0, 0); },
     [] {
         GLfloat c[4];
         glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
         return double(c[0]);
     }},
    {"hint", GL_HINT_BIT, [] { glHint(GL_FOG_HINT, GL_NICEST); },
     [] { return double(getInteger(GL_FOG_HINT)); }},
    {"list", GL_LIST_BIT, [] { glListBase(7); }, [] { return double(getInteger(GL_LIST_BASE)); }},
    {"texture", GL_TEXTURE_BIT, [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); },
     [] {
         GLint m;
         glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &m);
         return double(m);
     }},
    {"texture binding", GL_TEXTURE_BIT, [] { glBindTexture(GL_TEXTURE_2D, 5); },
     [] { return double(getInteger(GL_TEXTURE_BINDING_2D)); }},
    {"texture 1D binding", GL_TEXTURE_BIT, [] { glBindTexture(GL_TEXTURE_1D, 6); },
     [] { return double(getInteger(GL_TEXTURE_BINDING_1D)); }},
    // The bound texture objects' parameters (table 6.19), not only the unit's state.
    {"texture parameters", GL_TEXTURE_BIT,
     [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); },
     [] {
         GLint filter = 0;
         glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &filter);
         return double(filter);
     }},
    {"texture 1D max level", GL_TEXTURE_BIT, [] { glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 3); },
     [] {
         GLint level = 0;
         glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, &level);
         return double(level);
     }},
    {"scissor", GL_SCISSOR_BIT, [] { glScissor(1, 2, 3, 4); },
     [] {
         GLint s[4];
         glGetIntegerv(GL_SCISSOR_BOX, s);
         return double(s[3]);
     }},
};

TEST_F(AttribTest, EveryGroupRoundTrips) {
    for (const GroupCase& group : kGroups) {
        const double before = group.read();
        glPushAttrib(group.bit);
        group.change();
        ASSERT_NE(group.read(), before) << group.name << ": the change must be visible";
        glPopAttrib();
        EXPECT_EQ(group.read(), before) << group.name;
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << group.name;
    }
}

TEST_F(AttribTest, AllAttribBitsRestoresEveryGroup) {
    std::vector<double> before;
    for (const GroupCase& group : kGroups)
        before.push_back(group.read());
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    for (const GroupCase& group : kGroups)
        group.change();
    glPopAttrib();
    for (size_t i = 0; i < std::size(kGroups); ++i)
        EXPECT_EQ(kGroups[i].read(), before[i]) << kGroups[i].name;
}

TEST_F(AttribTest, OtherGroupsKeepTheirNewValues) {
    for (const GroupCase& group : kGroups) {
        for (const GroupCase& other : kGroups) {
            if ((other.bit | other.alsoSavedBy) & group.bit) continue;
            SetUp(); // fresh defaults for each pair
            glPushAttrib(group.bit);
            other.change();
            const double changed = other.read();
            glPopAttrib();
            EXPECT_EQ(other.read(), changed) << "pushing " << group.name << " restored " << other.name;
        }
    }
}

TEST_F(AttribTest, EnableBitRestoresFlagsOfOtherGroups) {
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_LINE_STIPPLE);
    glEnable(GL_CLIP_PLANE2);
    glDepthFunc(GL_GREATER);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
    EXPECT_FALSE(glIsEnabled(GL_LINE_STIPPLE));
    EXPECT_FALSE(glIsEnabled(GL_CLIP_PLANE2));
    EXPECT_EQ(getInteger(GL_DEPTH_FUNC), GL_GREATER); // not an enable: stays
}

// GL_CURRENT_BIT covers the current raster position; GL_PIXEL_MODE_BIT the pixel zoom and transfer.
TEST_F(AttribTest, RasterPositionAndPixelModeRoundTrip) {
    glWindowPos2i(3, 4);
    glPixelZoom(2.0f, 3.0f);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPushAttrib(GL_CURRENT_BIT | GL_PIXEL_MODE_BIT);
    glWindowPos2i(9, 10);
    glPixelZoom(1.0f, 1.0f);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPopAttrib();
    GLfloat position[4], zoomX, redScale;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, position);
    glGetFloatv(GL_ZOOM_X, &zoomX);
    glGetFloatv(GL_RED_SCALE, &redScale);
    EXPECT_EQ(position[0], 3.0f);
    EXPECT_EQ(position[1], 4.0f);
    EXPECT_EQ(zoomX, 2.0f);
    EXPECT_EQ(redScale, 0.5f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(AttribTest, StackDepthLimitsAndErrors) {
    EXPECT_EQ(getInteger(GL_MAX_ATTRIB_STACK_DEPTH), 16);
    EXPECT_EQ(getInteger(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
    for (int i = 0; i < 16; ++i)
        glPushAttrib(GL_CURRENT_BIT);
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 16);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPushAttrib(GL_CURRENT_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 16);
    for (int i = 0; i < 16; ++i)
        glPopAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPopAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 0);
}

TEST_F(AttribTest, ClientStackLimitsAndErrors) {
    for (int i = 0; i < 16; ++i)
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    EXPECT_EQ(getInteger(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    for (int i = 0; i < 16; ++i)
        glPopClientAttrib();
    glPopClientAttrib();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
    EXPECT_EQ(getInteger(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
}

TEST_F(AttribTest, InsideBeginEndIsAnInvalidOperation) {
    glBegin(GL_POINTS);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 0);
    glPushAttrib(GL_CURRENT_BIT);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 1);
}

TEST_F(AttribTest, ClientGroupsRoundTrip) {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    EXPECT_EQ(getInteger(GL_UNPACK_ALIGNMENT), 4);
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY)); // not in the pushed group

    const GLfloat vertices[6] = {};
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 8, vertices);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPopClientAttrib();
    EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
    EXPECT_EQ(getInteger(GL_VERTEX_ARRAY_STRIDE), 0);
    EXPECT_EQ(getInteger(GL_PACK_ALIGNMENT), 2);
}

TEST_F(AttribTest, ServerPairIsCompiledClientPairIsNot) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(6);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); // runs now, while compiling
    glEndList();
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 0);
    EXPECT_EQ(getInteger(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
    EXPECT_EQ(getFloat(GL_POINT_SIZE), 1.0f);
    glCallList(list);
    EXPECT_EQ(getInteger(GL_ATTRIB_STACK_DEPTH), 1);
    EXPECT_EQ(getFloat(GL_POINT_SIZE), 6.0f);
    glPopAttrib();
    EXPECT_EQ(getFloat(GL_POINT_SIZE), 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(AttribTest, PopRestoresDrawingState) {
    // Pixels, not only queries: a pop must reach the derived raster state.
    glViewport(0, 0, kWidth, kHeight);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    glPopAttrib();
    GLubyte pixel[4] = {};
    glReadPixels(kWidth / 2, kHeight / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[0], 0);
    glBegin(GL_POINTS);
    glVertex2f(0, 0);
    glEnd();
    glReadPixels(kWidth / 2, kHeight / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[0], 255);
}

} // namespace
} // namespace swgl::test
