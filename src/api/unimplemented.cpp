#include "api/unimplemented.h"

namespace swgl::context {
// Defined by the context module: records the error on the current context, no-op without one.
void recordError(unsigned int glErrorCode);
} // namespace swgl::context

namespace swgl::api {

void recordUnimplemented(const char* name) {
    (void)name; // kept in the signature so a later trace or log can say which entry point it was
    constexpr unsigned int glInvalidOperation = 0x0502;
    swgl::context::recordError(glInvalidOperation);
}

} // namespace swgl::api
