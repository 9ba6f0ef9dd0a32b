#pragma once
// How many bytes or values GL reads from or writes to client memory for a call, from the GL 1.5
// specification: the fuzzer hands the library buffers of exactly that size, so ASan reports any access
// past what GL allows. Every function returns 0 where the arguments are in error, because GL then
// reads and writes nothing.

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>

namespace swgl::fuzz {

// The pixel storage modes of one direction (GL 1.5 section 3.6.1, table 3.1).
struct PixelStoreModes {
    int rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
};

// The current unpack (pack = false) or pack modes; false where glGet is refused (between glBegin
// and glEnd).
bool queryPixelStore(bool pack, PixelStoreModes& modes);

// Bytes from the first element GL addresses to the end of the last one of a width x height image
// (GL 1.5 section 3.6.4): the last row ends at its last element, not at the padded row length.
size_t imageBytes(const PixelStoreModes& modes, int width, int height, GLenum format, GLenum type);

// Bytes of one element of a vertex array type (GL 1.5 table 2.4), 0 for an unknown type.
size_t arrayTypeBytes(GLenum type);

// Values written by glGetBooleanv/Integerv/Floatv/Doublev for `pname` (GL 1.5 tables 6.5-6.30).
int getValueCount(GLenum pname);

// Values read or written by the parameter vectors of glLight, glLightModel, glMaterial, glFog,
// glTexParameter, glTexEnv, glTexGen and glPointParameter (and their glGet counterparts).
int lightValueCount(GLenum pname);
int lightModelValueCount(GLenum pname);
int materialValueCount(GLenum pname);
int fogValueCount(GLenum pname);
int texParameterValueCount(GLenum pname);
int texEnvValueCount(GLenum pname);
int texGenValueCount(GLenum pname);
int pointParameterValueCount(GLenum pname);

// Components of an evaluator map target (GL 1.5 table 5.1), 0 for an unknown target.
int mapComponents(GLenum target);

// Bytes of one list name of glCallLists (GL 1.5 section 5.4), 0 for an unknown type.
size_t listNameBytes(GLenum type);

} // namespace swgl::fuzz
