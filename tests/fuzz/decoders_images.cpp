// Decoders of textures and pixel rectangles. Client images hold exactly the bytes GL's unpack rules
// address for the call's size, format, type and the current unpack modes (imageBytes), and buffers
// GL packs into exactly the bytes the pack rules address; proxies and calls GL must refuse get none.

#include "decoder_support.h"
#include "gl_sizes.h"

namespace swgl::fuzz {

namespace {

constexpr int kMaxTextureSide = 16384 + 2; // GL_MAX_TEXTURE_SIZE and a border: larger is an error

bool isProxy(GLenum target) {
    return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D;
}

// Texture image data: null (choice 0: GL makes the image undefined), or exactly what GL reads. Sizes
// past the largest texture give an empty block (GL must refuse them unread); sizes between 66 and
// that are left out, as the fuzzer keeps textures small.
bool textureData(Session& session, Input& in, GLenum target, int width, int height, GLenum format,
                 GLenum type, const void*& data) {
    const uint8_t choice = in.get<uint8_t>();
    const std::vector<uint8_t> bytes = in.blob();
    const bool tooLarge = width > kMaxTextureSide || height > kMaxTextureSide;
    if (!tooLarge && !smallImage(width, height) && !isProxy(target)) return false;
    data = nullptr;
    if (choice == 0) return true;
    size_t size = 0;
    if (!tooLarge && !isProxy(target) && !clientImageBytes(session, false, width, height, format, type, size))
        return false;
    data = session.allocate(size, bytes);
    return data != nullptr;
}

void decodeTexImage2D(Session& session, Input& in) {
    const auto [target, level, internalFormat, width, height, border, format, type] =
        in.args<GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum>();
    const void* data = nullptr;
    if (textureData(session, in, target, width, height, format, type, data))
        glTexImage2D(target, level, internalFormat, width, height, border, format, type, data);
}

void decodeTexImage1D(Session& session, Input& in) {
    const auto [target, level, internalFormat, width, border, format, type] =
        in.args<GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum>();
    const void* data = nullptr;
    if (textureData(session, in, target, width, 1, format, type, data))
        glTexImage1D(target, level, internalFormat, width, border, format, type, data);
}

void decodeTexSubImage2D(Session& session, Input& in) {
    const auto [target, level, x, y, width, height, format, type] =
        in.args<GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum>();
    const void* data = nullptr;
    if (textureData(session, in, target, width, height, format, type, data))
        glTexSubImage2D(target, level, x, y, width, height, format, type, data);
}

void decodeTexSubImage1D(Session& session, Input& in) {
    const auto [target, level, x, width, format, type] =
        in.args<GLenum, GLint, GLint, GLsizei, GLenum, GLenum>();
    const void* data = nullptr;
    if (textureData(session, in, target, width, 1, format, type, data))
        glTexSubImage1D(target, level, x, width, format, type, data);
}

// The copies read the framebuffer only; their size is kept small as for the images.
void decodeCopyTexImage2D(Session&, Input& in) {
    const auto [target, level, internalFormat, x, y, width, height, border] =
        in.args<GLenum, GLint, GLenum, GLint, GLint, GLsizei, GLsizei, GLint>();
    if (smallImage(width, height) || width > kMaxTextureSide || height > kMaxTextureSide)
        glCopyTexImage2D(target, level, internalFormat, x, y, width, height, border);
}

void decodeCopyTexImage1D(Session&, Input& in) {
    const auto [target, level, internalFormat, x, y, width, border] =
        in.args<GLenum, GLint, GLenum, GLint, GLint, GLsizei, GLint>();
    if (smallImage(width, 1) || width > kMaxTextureSide)
        glCopyTexImage1D(target, level, internalFormat, x, y, width, border);
}

void decodeGetTexImage(Session& session, Input& in) {
    const auto [target, level, format, type] = in.args<GLenum, GLint, GLenum, GLenum>();
    GLint width = 0, height = 0;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &width);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &height);
    glGetError(); // a bad target or level: GL must refuse glGetTexImage as well
    size_t size = 0;
    if (!clientImageBytes(session, true, width, height, format, type, size)) return;
    if (uint8_t* out = session.allocate(size)) glGetTexImage(target, level, format, type, out);
}

void decodeCompressedTexImage2D(Session& session, Input& in) {
    const auto [target, level, internalFormat, width, height, border] =
        in.args<GLenum, GLint, GLenum, GLsizei, GLsizei, GLint>();
    const std::vector<uint8_t> bytes = in.blob();
    if (const uint8_t* data = session.allocate(bytes.size(), bytes))
        glCompressedTexImage2D(target, level, internalFormat, width, height, border, GLsizei(bytes.size()),
                               data);
}

// Texture objects (GL 1.5 section 3.8.12).
void decodeGenTextures(Session& session, Input& in) {
    const uint8_t count = in.get<uint8_t>();
    if (GLuint* names = session.allocateValues<GLuint>(count)) glGenTextures(count, names);
}

void decodeDeleteTextures(Session& session, Input& in) {
    const std::vector<GLuint> names = in.list<GLuint>();
    if (const GLuint* exact = session.allocateValues<GLuint>(names.size(), names))
        glDeleteTextures(GLsizei(names.size()), exact);
}

void decodePrioritizeTextures(Session& session, Input& in) {
    const std::vector<GLuint> names = in.list<GLuint>();
    const std::vector<GLfloat> priorities = in.list<GLfloat>();
    const GLuint* exactNames = session.allocateValues<GLuint>(names.size(), names);
    const GLfloat* exactPriorities = session.allocateValues<GLfloat>(names.size(), priorities);
    if (exactNames && exactPriorities)
        glPrioritizeTextures(GLsizei(names.size()), exactNames, exactPriorities);
}

void decodeAreTexturesResident(Session& session, Input& in) {
    const std::vector<GLuint> names = in.list<GLuint>();
    const GLuint* exactNames = session.allocateValues<GLuint>(names.size(), names);
    GLboolean* residences = session.allocateValues<GLboolean>(names.size());
    if (exactNames && residences) glAreTexturesResident(GLsizei(names.size()), exactNames, residences);
}

// Pixel rectangles (GL 1.5 sections 3.6, 3.7, 4.3).
void decodeDrawPixels(Session& session, Input& in) {
    const auto [width, height, format, type, choice] = in.args<GLsizei, GLsizei, GLenum, GLenum, uint8_t>();
    const std::vector<uint8_t> bytes = in.blob();
    size_t size = 0;
    if (!smallImage(width, height) || !clientImageBytes(session, false, width, height, format, type, size))
        return;
    const uint8_t* data = choice ? session.allocate(size, bytes) : nullptr;
    if (data || !choice) glDrawPixels(width, height, format, type, data);
}

void decodeReadPixels(Session& session, Input& in) {
    const auto [x, y, width, height, format, type] =
        in.args<GLint, GLint, GLsizei, GLsizei, GLenum, GLenum>();
    size_t size = 0;
    if (!smallImage(width, height) || !clientImageBytes(session, true, width, height, format, type, size))
        return;
    if (uint8_t* out = session.allocate(size)) glReadPixels(x, y, width, height, format, type, out);
}

void decodeBitmap(Session& session, Input& in) {
    const auto [width, height, xOrigin, yOrigin, xMove, yMove, choice] =
        in.args<GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, uint8_t>();
    const std::vector<uint8_t> bytes = in.blob();
    size_t size = 0;
    if (!smallImage(width, height) ||
        !clientImageBytes(session, false, width, height, GL_COLOR_INDEX, GL_BITMAP, size))
        return;
    const uint8_t* data = choice ? session.allocate(size, bytes) : nullptr;
    if (data || !choice) glBitmap(width, height, xOrigin, yOrigin, xMove, yMove, data);
}

} // namespace

const Call kImageCalls[] = {
    {"glTexImage2D", "uiiiiiuubB", decodeTexImage2D},
    {"glTexImage1D", "uiiiiuubB", decodeTexImage1D},
    {"glTexSubImage2D", "uiiiiiuubB", decodeTexSubImage2D},
    {"glTexSubImage1D", "uiiiuubB", decodeTexSubImage1D},
    {"glCopyTexImage2D", "", decodeCopyTexImage2D},
    {"glCopyTexImage1D", "", decodeCopyTexImage1D},
    {"glCopyTexSubImage2D", "", scalarCall<glCopyTexSubImage2D>},
    {"glCopyTexSubImage1D", "", scalarCall<glCopyTexSubImage1D>},
    {"glGetTexImage", "uiuu", decodeGetTexImage},
    {"glCompressedTexImage2D", "uiuiiiB", decodeCompressedTexImage2D},
    {"glGenTextures", "b", decodeGenTextures},
    {"glDeleteTextures", "U", decodeDeleteTextures},
    {"glBindTexture", "", scalarCall<glBindTexture>},
    {"glIsTexture", "", scalarCall<glIsTexture>},
    {"glPrioritizeTextures", "UF", decodePrioritizeTextures},
    {"glAreTexturesResident", "U", decodeAreTexturesResident},
    {"glDrawPixels", "iiuubB", decodeDrawPixels},
    {"glReadPixels", "iiiiuu", decodeReadPixels},
    {"glCopyPixels", "", scalarCall<glCopyPixels>},
    {"glBitmap", "iiffffbB", decodeBitmap},
};
const size_t kImageCallCount = std::size(kImageCalls);

} // namespace swgl::fuzz
