#pragma once
// How entry points reach the context. A compilable command is a callable on the Context: submit()
// runs it now, records it into the display list being compiled, or both (GL_COMPILE_AND_EXECUTE), so
// immediate execution and display lists share one path. Errors are raised when a command runs, so a
// recorded command reports its errors when the list is called (as Mesa does for most commands).

#include "context/context.h"
#include "context/current.h"

#include <utility>

namespace swgl::context {

template <class CommandFn> void submit(CommandFn&& command) {
    Context* ctx = currentContext();
    if (!ctx) return;
    if (ctx->lists.compiling()) {
        ctx->lists.record(Command(command));
        if (!ctx->lists.executesWhileCompiling()) return;
    }
    command(*ctx);
}

// Commands GL never compiles (GL 1.5 section 5.4: queries, client state, glGenLists, glFlush, ...)
// run at once, even while a list is being compiled. Returns `fallback` without a current context.
template <class CommandFn, class Result = std::invoke_result_t<CommandFn, Context&>>
Result runNow(CommandFn&& command, Result fallback = Result()) {
    Context* ctx = currentContext();
    if (!ctx) return fallback;
    return command(*ctx);
}

template <class CommandFn> void runNowVoid(CommandFn&& command) {
    if (Context* ctx = currentContext()) command(*ctx);
}

// Whether a command submitted now is refused unrecorded: between glBegin and glEnd with no list being
// compiled. Commands that copy client memory at call time (images, bitmaps, stipples) copy nothing
// then, as GL reads nothing for a refused command (reading first was found by tests/fuzz).
inline bool refusedUnrecorded(const Context& ctx) {
    return ctx.insideBeginEnd && !ctx.lists.compiling();
}

// Most commands are illegal between glBegin and glEnd: GL_INVALID_OPERATION, nothing else happens.
inline bool rejectInsideBeginEnd(Context& ctx) {
    if (!ctx.insideBeginEnd) return false;
    setError(ctx, GL_INVALID_OPERATION);
    return true;
}

} // namespace swgl::context
