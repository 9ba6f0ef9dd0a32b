#pragma once
// How entry points reach the context. A compilable command is a callable on the Context: submit()
// runs it now, records it into the display list being compiled, or both (GL_COMPILE_AND_EXECUTE), so
// immediate execution and display lists share one path. Errors are raised when a command runs, so a
// recorded command reports its errors when the list is called (as Mesa does for most commands).

#include "context/context.h"
#include "context/current.h"
#include "context/out_of_memory.h"

#include <utility>

namespace swgl::context {

// Out of line and cold: building the std::function a list holds stays off the path of a command run
// now (its registers and stack made every entry point's prologue longer). A list that cannot grow keeps
// the commands it has (GL_OUT_OF_MEMORY, as Mesa raises it): false then.
template <class CommandFn> [[gnu::noinline, gnu::cold]] bool record(Context& ctx, const CommandFn& command) {
    if (completesWithinMemory([&] { ctx.lists.record(Command(command)); })) return true;
    setError(ctx, GL_OUT_OF_MEMORY);
    return false;
}

// Runs one command (an entry point's or a display list's) on `ctx`: an allocation it is refused stops
// it with GL_OUT_OF_MEMORY (out_of_memory.h), and the commands after it run as usual.
template <class CommandFn> void runCommand(Context& ctx, const CommandFn& command) {
    if (!completesWithinMemory([&] { command(ctx); })) setError(ctx, GL_OUT_OF_MEMORY);
}

template <class CommandFn> void submit(CommandFn&& command) {
    Context* ctx = currentContext();
    if (!ctx) return;
    if (ctx->lists.compiling()) [[unlikely]] {
        if (!record(*ctx, command)) return;
        if (!ctx->lists.executesWhileCompiling()) return;
    }
    runCommand(*ctx, command);
}

// Commands GL never compiles (GL 1.5 section 5.4: queries, client state, glGenLists, glFlush, ...)
// run at once, even while a list is being compiled. Returns `fallback` without a current context, or
// when the command ran out of memory.
template <class CommandFn, class Result = std::invoke_result_t<CommandFn, Context&>>
Result runNow(CommandFn&& command, Result fallback = Result()) {
    Context* ctx = currentContext();
    if (!ctx) return fallback;
    Result result = fallback;
    if (!completesWithinMemory([&] { result = command(*ctx); })) setError(*ctx, GL_OUT_OF_MEMORY);
    return result;
}

template <class CommandFn> void runNowVoid(CommandFn&& command) {
    if (Context* ctx = currentContext()) runCommand(*ctx, command);
}

// Work an entry point does at call time, before it submits its command (an image unpacked when the
// command is issued, section 5.4): the same guard, the error on the current context.
template <class Body> void atCallTime(Body&& body) {
    if (!completesWithinMemory(body)) recordError(GL_OUT_OF_MEMORY);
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
