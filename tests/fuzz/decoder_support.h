#pragma once
// The pieces every call decoder is made of. A decoder reads its arguments from the input in a fixed
// layout (its signature: one letter a value, see encode_seed.py), builds exactly-sized client buffers
// where the call takes pointers, and makes the call.

#include "fuzz_input.h"
#include "fuzz_session.h"
#include "gl_sizes.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <tuple>

namespace swgl::fuzz {

using Decoder = void (*)(Session&, Input&);

// One row of the decoder table. An empty signature means the call takes only scalars, read in the
// order and widths of its C prototype (the encoder reads the prototype from include/GL); "-" means
// no arguments at all.
struct Call {
    const char* name;
    const char* signature;
    Decoder decode;
};

template <class R, class... P> std::tuple<P...> readArguments(R (*)(P...), Input& in) {
    return in.args<P...>();
}

// A call whose parameters are all scalars: every value, enum and bit mask straight from the input.
template <auto Function> void scalarCall(Session&, Input& in) {
    std::apply(Function, readArguments(Function, in));
}

// The same for a call that changes client state (arrays, pixel storage): what was taken at glBegin
// may no longer hold.
template <auto Function> void clientStateCall(Session& session, Input& in) {
    scalarCall<Function>(session, in);
    session.atBegin.layout = {};
    session.atBegin.pixelStoreKnown = false;
}

// The bytes of client pixels a width x height call reads now (pack: writes): none where GL refuses it
// unread, else exactly what the pixel-store modes address. False where the modes are unknown.
inline bool clientImageBytes(const Session& session, bool pack, int width, int height, GLenum format,
                             GLenum type, size_t& bytes) {
    bytes = 0;
    // Packing calls (glReadPixels, glGetTexImage, ...) are never compiled: refused inside glBegin.
    if (session.refusedUnread() || (pack && !queriesAnswer())) return true;
    PixelStoreModes modes;
    if (!session.pixelStore(pack, modes)) return false;
    bytes = imageBytes(modes, width, height, format, type);
    return true;
}

// A call taking one pointer to Count values of T (glVertex3fv, glLoadMatrixf, ...), values from a list.
template <class T, size_t Count, void (*Function)(const T*)>
void fixedVectorCall(Session& session, Input& in) {
    if (const T* values = session.allocateValues<T>(Count, in.list<T>())) Function(values);
}

// glLightfv-style: two enums, then as many values as the spec gives for the pname.
template <class T, void (*Function)(GLenum, GLenum, const T*), int (*Count)(GLenum)>
void parameterVectorCall(Session& session, Input& in) {
    const auto [target, pname] = in.args<GLenum, GLenum>();
    if (const T* values = session.allocateValues<T>(Count(pname), in.list<T>()))
        Function(target, pname, values);
}

// glFogfv-style: one pname, then its values.
template <class T, void (*Function)(GLenum, const T*), int (*Count)(GLenum)>
void pnameVectorCall(Session& session, Input& in) {
    const GLenum pname = in.get<GLenum>();
    if (const T* values = session.allocateValues<T>(Count(pname), in.list<T>())) Function(pname, values);
}

// glGetLightfv-style: two enums, and room for exactly the values the spec gives for the pname.
template <class T, void (*Function)(GLenum, GLenum, T*), int (*Count)(GLenum)>
void getParameterVectorCall(Session& session, Input& in) {
    const auto [target, pname] = in.args<GLenum, GLenum>();
    if (T* values = session.allocateValues<T>(Count(pname))) Function(target, pname, values);
}

// glGetFloatv-style: one pname.
template <class T, void (*Function)(GLenum, T*), int (*Count)(GLenum)>
void getPnameCall(Session& session, Input& in) {
    const GLenum pname = in.get<GLenum>();
    if (T* values = session.allocateValues<T>(Count(pname))) Function(pname, values);
}

// Whether a width x height rectangle of client pixels is small enough to hand over: the fuzzer keeps
// images to 66 x 66 (64 and a border) so an input runs in milliseconds.
constexpr int kMaxImageSide = 66;
inline bool smallImage(int width, int height) {
    return width <= 0 || height <= 0 || int64_t(width) * height <= kMaxImageSide * kMaxImageSide;
}

// The rows of the table, by area, in the order their opcodes run (decoders_state.cpp,
// decoders_arrays.cpp, decoders_images.cpp, decoders_queries.cpp).
extern const Call kStateCalls[];
extern const size_t kStateCallCount;
extern const Call kArrayCalls[];
extern const size_t kArrayCallCount;
extern const Call kImageCalls[];
extern const size_t kImageCallCount;
extern const Call kQueryCalls[];
extern const size_t kQueryCallCount;

} // namespace swgl::fuzz
