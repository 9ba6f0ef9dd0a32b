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

} // namespace swgl::raster
