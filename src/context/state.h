#pragma once
// GL state, grouped the way glPushAttrib groups it (GL 1.5 section 6.1.14, table 6.6 onward).
// Plain data: setters in src/api write it and mark dirty bits; validate() derives from it.

#include "context/evaluators.h"
#include "lighting/lighting_state.h"
#include "math/mat4.h"
#include "math/vec.h"
#include "raster/raster.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <vector>

namespace swgl::context {

constexpr int kMaxClipPlanes = 6;
constexpr int kMaxModelviewStackDepth = 32;  // Mesa's MAX_MODELVIEW_STACK_DEPTH
constexpr int kMaxProjectionStackDepth = 32; // Mesa's MAX_PROJECTION_STACK_DEPTH
constexpr int kMaxTextureStackDepth = 10;    // Mesa's MAX_TEXTURE_STACK_DEPTH
constexpr int kMaxListNesting = 64;          // GL_MAX_LIST_NESTING, as Mesa
constexpr int kMaxViewportSize = 16384;      // GL_MAX_VIEWPORT_DIMS, as Mesa's llvmpipe

// The "current" values glColor, glSecondaryColor, glNormal, glTexCoord, glFogCoord and glEdgeFlag set
// (table 6.5).
struct CurrentState {
    Vec4 color{1, 1, 1, 1};
    Vec4 secondaryColor{0, 0, 0, 1}; // glSecondaryColor sets RGB; alpha stays 1 (as Mesa reports it)
    float fogCoord = 0;
    Vec3 normal{0, 0, 1};
    Vec4 texCoord{0, 0, 0, 1};
    bool edgeFlag = true;
};

struct ViewportState {
    int x = 0, y = 0, width = 0, height = 0;
    double zNear = 0.0, zFar = 1.0;
};

struct TransformState {
    GLenum matrixMode = GL_MODELVIEW;
    bool normalize = false;
    bool rescaleNormal = false;
    bool clipPlaneEnabled[kMaxClipPlanes] = {};
    std::array<Vec4, kMaxClipPlanes> eyeClipPlanes{}; // transformed by the inverse modelview at glClipPlane
};

struct DepthState {
    bool test = false;
    GLenum func = GL_LESS;
    bool writeMask = true;
    double clearValue = 1.0;
};

struct ColorBufferState {
    Vec4 clearColor{0, 0, 0, 0};
    bool writeMask[4] = {true, true, true, true};
    bool dither = true; // accepted and reported; a true-colour 8-bit target has nothing to dither
    bool blend = false, alphaTest = false, colorLogicOp = false;
    GLenum alphaFunc = GL_ALWAYS;
    float alphaRef = 0.0f; // clamped to [0, 1] by glAlphaFunc
    GLenum blendSrcRGB = GL_ONE, blendDstRGB = GL_ZERO;
    GLenum blendSrcAlpha = GL_ONE, blendDstAlpha = GL_ZERO;
    GLenum blendEquationRGB = GL_FUNC_ADD, blendEquationAlpha = GL_FUNC_ADD;
    Vec4 blendColor{0, 0, 0, 0}; // clamped to [0, 1] by glBlendColor (GL 1.4), as Mesa reads it back
    GLenum logicOp = GL_COPY;
    GLenum drawBuffer = GL_FRONT; // set to GL_BACK at the first binding to a double-buffered surface
};

struct StencilState {
    bool test = false;
    int clearValue = 0;
    uint32_t writeMask = 0xFFu; // all stencil bits; Mesa 22 reports 255 by default (measured)
    GLenum func = GL_ALWAYS;
    int ref = 0;                // stored as given; clamped to [0, 2^bits - 1] when used
    uint32_t valueMask = 0xFFu; // all stencil bits; Mesa 22 reports 255 by default (measured)
    GLenum fail = GL_KEEP, depthFail = GL_KEEP, depthPass = GL_KEEP;
};

struct ScissorState {
    bool test = false;
    int x = 0, y = 0, width = 0, height = 0;
};

struct PolygonState {
    bool cullFace = false;
    GLenum cullFaceMode = GL_BACK;
    GLenum frontFace = GL_CCW;
    GLenum frontMode = GL_FILL;
    GLenum backMode = GL_FILL;
    bool smooth = false;  // GL_POLYGON_SMOOTH, accepted and reported only
    bool stipple = false; // GL_POLYGON_STIPPLE; the pattern is PolygonStippleState
    bool offsetFill = false, offsetLine = false, offsetPoint = false;
    float offsetFactor = 0, offsetUnits = 0;
};

// glPolygonStipple's pattern (GL 1.5 section 3.5.2; layout in raster.h), saved by GL_POLYGON_STIPPLE_BIT.
// Initially all ones.
struct PolygonStippleState {
    raster::PolygonStipplePattern pattern = raster::kSolidPolygonStipple;
};

constexpr int kMaxLights = lighting::kMaxLights;

struct LightingState {
    LightingState();
    GLenum shadeModel = GL_SMOOTH;
    bool lighting = false;
    bool lightEnabled[kMaxLights] = {};
    bool colorMaterial = false;
    GLenum colorMaterialFace = GL_FRONT_AND_BACK; // as given to glColorMaterial, for glGet
    GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
    lighting::ColorMaterial colorMaterialTracking;
    lighting::Material material[2]; // front, back
    lighting::Light lights[kMaxLights];
    lighting::LightModel model;
};

struct FogState {
    bool enabled = false;
    GLenum mode = GL_EXP;
    float density = 1, start = 0, end = 1;
    Vec4 color{0, 0, 0, 0};
    float index = 0;
    GLenum coordinateSource = GL_FRAGMENT_DEPTH;
    // GL_COLOR_SUM (GL 1.5 section 3.9): unlit fragments add the secondary colour. Saved by GL_FOG_BIT
    // and GL_ENABLE_BIT as table 6.11 says (Mesa 22 restores it with neither, measured).
    bool colorSum = false;
};

// One coordinate's glTexGen state (table 6.18); S and T start with the object and eye planes
// (1, 0, 0, 0) and (0, 1, 0, 0), R and Q with zero planes.
struct TexGenCoordState {
    bool enabled = false; // GL_TEXTURE_GEN_S .. GL_TEXTURE_GEN_Q
    GLenum mode = GL_EYE_LINEAR;
    Vec4 objectPlane;
    Vec4 eyePlane; // stored multiplied by the inverse modelview current at glTexGen
};

// GL_COMBINE's parameters of the texture environment (GL 1.5 section 3.8.13, table 6.19), as glTexEnv
// set them; index i of the arrays is argument i (GL_SOURCE0_RGB ... GL_OPERAND2_ALPHA).
struct TexEnvCombineState {
    GLenum rgbFunction = GL_MODULATE, alphaFunction = GL_MODULATE; // GL_COMBINE_RGB, GL_COMBINE_ALPHA
    GLenum rgbSource[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
    GLenum alphaSource[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
    GLenum rgbOperand[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
    GLenum alphaOperand[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
    float rgbScale = 1.0f, alphaScale = 1.0f; // GL_RGB_SCALE, GL_ALPHA_SCALE: 1, 2 or 4
};

struct TextureState {
    bool texture1D = false, texture2D = false;
    TexGenCoordState texGen[4] = {{false, GL_EYE_LINEAR, {1, 0, 0, 0}, {1, 0, 0, 0}},
                                  {false, GL_EYE_LINEAR, {0, 1, 0, 0}, {0, 1, 0, 0}},
                                  {},
                                  {}}; // S, T, R, Q
    GLuint binding1D = 0;              // GL_TEXTURE_BINDING_1D
    GLuint binding2D = 0;              // GL_TEXTURE_BINDING_2D; the objects are in Context::textures
    GLenum envMode = GL_MODULATE;
    Vec4 envColor{0, 0, 0, 0}; // clamped to [0, 1] by glTexEnv
    TexEnvCombineState combine;
    float lodBias = 0.0f; // GL 1.4: GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS, as given
};

struct PointLineState {
    float pointSize = 1.0f;
    float lineWidth = 1.0f;
    bool pointSmooth = false, lineSmooth = false, lineStipple = false;
    int lineStippleFactor = 1;
    uint16_t lineStipplePattern = 0xFFFF;
};

struct HintState {
    GLenum perspectiveCorrection = GL_DONT_CARE;
    GLenum pointSmooth = GL_DONT_CARE;
    GLenum lineSmooth = GL_DONT_CARE;
    GLenum polygonSmooth = GL_DONT_CARE;
    GLenum fog = GL_DONT_CARE;
    GLenum phong = GL_DONT_CARE; // GL_PHONG_HINT_WIN
};

// glPixelStore's pack and unpack parameters (table 6.17).
struct PixelStoreModes {
    bool swapBytes = false, lsbFirst = false;
    int rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
    int imageHeight = 0, skipImages = 0;
};

struct PixelStoreState {
    PixelStoreModes pack, unpack;
};

// The current raster position (GL 1.5 section 2.13): set by glRasterPos / glWindowPos, read by glBitmap,
// glDrawPixels and glCopyPixels. An invalid position keeps the other values (Mesa 22 leaves them as they
// were, measured). Part of glPushAttrib's GL_CURRENT_BIT.
struct RasterPosState {
    bool valid = true;
    Vec4 windowPos{0, 0, 0, 1}; // window x, y, z; w holds the clip-space w (as Mesa reports it)
    float distance = 0;         // eye-space distance, for fog
    Vec4 color{1, 1, 1, 1};     // lit if lighting was on, clamped to [0, 1]
    Vec4 texCoord{0, 0, 0, 1};  // transformed by the texture matrix
};

// glPixelMap's ten tables (GL 1.5 section 3.6.3, table 6.20), indexed by map - GL_PIXEL_MAP_I_TO_I
// (I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A, R_TO_R, G_TO_G, B_TO_B, A_TO_A). Each holds 1 to
// kMaxPixelMapTable values; all start as the one value 0.
constexpr int kPixelMapCount = 10;
constexpr int kMaxPixelMapTable = 256; // GL_MAX_PIXEL_MAP_TABLE, as Mesa 22 reports it (measured)

struct PixelMaps {
    PixelMaps() {
        for (std::vector<float>& table : tables)
            table.assign(1, 0.0f);
    }
    std::vector<float>& of(GLenum map) { return tables[map - GL_PIXEL_MAP_I_TO_I]; }
    const std::vector<float>& of(GLenum map) const { return tables[map - GL_PIXEL_MAP_I_TO_I]; }
    std::array<std::vector<float>, kPixelMapCount> tables;
};

// glPixelTransfer, glPixelMap and glPixelZoom (tables 6.18-6.20); glPushAttrib's GL_PIXEL_MODE_BIT.
struct PixelTransferState {
    float colorScale[4] = {1, 1, 1, 1}; // GL_RED_SCALE .. GL_ALPHA_SCALE
    float colorBias[4] = {0, 0, 0, 0};
    float depthScale = 1, depthBias = 0;
    int indexShift = 0, indexOffset = 0;
    bool mapColor = false, mapStencil = false; // GL_MAP_COLOR, GL_MAP_STENCIL: apply `maps`
    PixelMaps maps;
    float zoomX = 1, zoomY = 1;
    GLenum readBuffer = GL_FRONT; // GL_READ_BUFFER belongs to GL_PIXEL_MODE_BIT (table 6.19)
};

// The server state groups glPushAttrib saves, as one struct: the Context is one, and so is each entry
// of the attribute stack (attrib_stack.h), so a push copies them all at once.
struct AttribGroups {
    CurrentState current;
    RasterPosState rasterPos; // with current: GL_CURRENT_BIT
    ViewportState viewport;
    TransformState transform;
    DepthState depth;
    ColorBufferState colorBuffer;
    StencilState stencil;
    ScissorState scissor;
    PolygonState polygon;
    PolygonStippleState polygonStipple;
    LightingState lighting;
    FogState fog;
    TextureState texture;
    PointLineState pointLine;
    HintState hints;
    PixelTransferState pixelTransfer; // GL_PIXEL_MODE_BIT
    EvalState eval;                   // GL_EVAL_BIT (evaluators.h)
};

} // namespace swgl::context
