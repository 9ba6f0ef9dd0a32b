#include "context/current.h"

#include "context/context.h"

namespace swgl::context {

namespace current_detail {
constinit thread_local Context* tCurrentContext = nullptr;
}

void setCurrentContext(Context* ctx) {
    current_detail::tCurrentContext = ctx;
}

void recordError(unsigned int glErrorCode) {
    if (Context* ctx = currentContext()) setError(*ctx, glErrorCode);
}

} // namespace swgl::context
