#include "raster/stencil.h"

#include "raster/compare.h"

namespace swgl::raster {

bool stencilTestPasses(const StencilState& stencil, uint8_t stored) {
    const unsigned ref = stencil.ref & stencil.valueMask;
    const unsigned value = stored & stencil.valueMask;
    return compareValues(stencil.func, ref, value);
}

namespace {

// INCR and DECR saturate at 0 and 2^8 - 1; the _WRAP forms wrap modulo 2^8.
uint8_t operate(StencilOp op, uint8_t stored, uint8_t ref) {
    switch (op) {
    case StencilOp::Keep:
        return stored;
    case StencilOp::Zero:
        return 0;
    case StencilOp::Replace:
        return ref;
    case StencilOp::Incr:
        return stored == 0xFF ? stored : uint8_t(stored + 1);
    case StencilOp::Decr:
        return stored == 0 ? stored : uint8_t(stored - 1);
    case StencilOp::Invert:
        return uint8_t(~stored);
    case StencilOp::IncrWrap:
        return uint8_t(stored + 1);
    case StencilOp::DecrWrap:
        return uint8_t(stored - 1);
    }
    return stored;
}

} // namespace

uint8_t applyStencilOp(const StencilState& stencil, StencilOp op, uint8_t stored) {
    const uint8_t updated = operate(op, stored, stencil.ref);
    return uint8_t((stored & ~stencil.writeMask) | (updated & stencil.writeMask));
}

} // namespace swgl::raster
