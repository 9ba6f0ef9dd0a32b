#pragma once
// The eight GL comparison functions (GL 1.5 sections 4.1.4-4.1.6), shared by the alpha, stencil and
// depth tests: is `fragmentValue` FUNC `storedValue`?

#include "raster/raster.h"

namespace swgl::raster {

template <class T> bool compareValues(CompareFunc func, T fragmentValue, T storedValue) {
    switch (func) {
    case CompareFunc::Never:
        return false;
    case CompareFunc::Less:
        return fragmentValue < storedValue;
    case CompareFunc::Equal:
        return fragmentValue == storedValue;
    case CompareFunc::LessEqual:
        return fragmentValue <= storedValue;
    case CompareFunc::Greater:
        return fragmentValue > storedValue;
    case CompareFunc::NotEqual:
        return fragmentValue != storedValue;
    case CompareFunc::GreaterEqual:
        return fragmentValue >= storedValue;
    case CompareFunc::Always:
        return true;
    }
    return false;
}

// compareValues for integers, without a branch: each CompareFunc's value is the set of outcomes it
// accepts (bit 0 less, bit 1 equal, bit 2 greater), as GL's own enums are. A per-pixel switch cost the
// line walk about eight instructions a pixel. Not for floats: NaN is none of the three.
inline bool compareUnsigned(CompareFunc func, uint32_t fragmentValue, uint32_t storedValue) {
    static_assert(int(CompareFunc::Less) == 1 && int(CompareFunc::Equal) == 2 &&
                  int(CompareFunc::Greater) == 4 && int(CompareFunc::Always) == 7);
    const int outcome = int(fragmentValue >= storedValue) + int(fragmentValue > storedValue);
    return (uint32_t(func) >> outcome) & 1;
}

} // namespace swgl::raster
