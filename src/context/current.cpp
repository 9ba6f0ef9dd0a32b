#include "context/current.h"

#include "context/context.h"

namespace swgl::context {

namespace {
thread_local Context* tCurrentContext = nullptr;
}

Context* currentContext() { return tCurrentContext; }
void setCurrentContext(Context* ctx) { tCurrentContext = ctx; }

void recordError(unsigned int glErrorCode) {
    if (Context* ctx = currentContext()) setError(*ctx, glErrorCode);
}

} // namespace swgl::context
