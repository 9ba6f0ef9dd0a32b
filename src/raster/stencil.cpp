#include "raster/stencil.h"

namespace swgl::raster {

bool stencilTestPasses(const StencilState& stencil, uint8_t stored) {
    const unsigned ref = stencil.ref & stencil.valueMask;
    const unsigned value = stored & stencil.valueMask;
    switch (stencil.func) {
    case CompareFunc::Never:
        return false;
    case CompareFunc::Less:
        return ref < value;
    case CompareFunc::Equal:
        return ref == value;
    case CompareFunc::LessEqual:
        return ref <= value;
    case CompareFunc::Greater:
        return ref > value;
    case CompareFunc::NotEqual:
        return ref != value;
    case CompareFunc::GreaterEqual:
        return ref >= value;
    case CompareFunc::Always:
        return true;
    }
    return false;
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
