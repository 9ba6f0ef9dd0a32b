// The command-stream fuzzer (README.md): each input is a sequence of GL calls, one opcode byte
// choosing a row of the decoder table and the arguments following in the row's layout, run on an
// OSMesa context. After every call glGetError must give one of GL's error codes; after the last,
// the frame is finished and read back. Everything else (crashes, reads and writes past the buffers
// GL was given, leaks, hangs, allocations past the bounds) the sanitizers and libFuzzer report.

#include "decoder_support.h"

#include <GL/gl.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

namespace swgl::fuzz {

namespace {

constexpr size_t kMaxCallsPerInput = 4000;

// The error codes GL 1.5 has (section 2.5), and GL_TABLE_TOO_LARGE of the imaging subset.
bool isErrorCode(GLenum error) {
    static constexpr GLenum kCodes[] = {GL_NO_ERROR,          GL_INVALID_ENUM,   GL_INVALID_VALUE,
                                        GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW,
                                        GL_OUT_OF_MEMORY,     GL_TABLE_TOO_LARGE};
    for (GLenum code : kCodes)
        if (error == code) return true;
    return false;
}

// The whole table: the areas' rows one after another (encode_seed.py numbers them the same way).
std::vector<const Call*> buildTable() {
    std::vector<const Call*> table;
    const std::pair<const Call*, size_t> areas[] = {{kStateCalls, kStateCallCount},
                                                    {kArrayCalls, kArrayCallCount},
                                                    {kImageCalls, kImageCallCount},
                                                    {kQueryCalls, kQueryCallCount}};
    for (const auto& [rows, count] : areas)
        for (size_t i = 0; i < count; ++i)
            table.push_back(&rows[i]);
    return table;
}

const std::vector<const Call*>& table() {
    static const std::vector<const Call*> calls = buildTable();
    return calls;
}

// SWGL_FUZZ_TRACE=1 prints each call's name before it runs, to read a finding's input.
bool tracing() {
    static const bool enabled = std::getenv("SWGL_FUZZ_TRACE") != nullptr;
    return enabled;
}

void runCall(Session& session, Input& in) {
    const Call& call = *table()[in.get<uint8_t>() % table().size()];
    if (tracing()) std::fprintf(stderr, "swgl_command_fuzz: %s\n", call.name);
    call.decode(session, in);
    const GLenum error = glGetError();
    if (tracing() && error != GL_NO_ERROR) std::fprintf(stderr, "swgl_command_fuzz:   error 0x%x\n", error);
    if (!isErrorCode(error)) {
        std::fprintf(stderr, "swgl_command_fuzz: %s left glGetError() = 0x%x, not a GL error code\n",
                     call.name, error);
        std::abort();
    }
}

} // namespace

} // namespace swgl::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (swgl::fuzz::table().size() > 256) {
        std::fprintf(stderr, "swgl_command_fuzz: %zu calls do not fit one opcode byte\n",
                     swgl::fuzz::table().size());
        std::abort();
    }
    // SWGL_FUZZ_LIST_CALLS=1: the table, one name an opcode, for encode_seed.py --check.
    if (std::getenv("SWGL_FUZZ_LIST_CALLS")) {
        for (const swgl::fuzz::Call* call : swgl::fuzz::table())
            std::printf("%s\n", call->name);
        std::exit(0);
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    swgl::fuzz::Session session;
    swgl::fuzz::Input in(data, size);
    for (size_t calls = 0; !in.done() && calls < swgl::fuzz::kMaxCallsPerInput; ++calls)
        swgl::fuzz::runCall(session, in);
    session.finishFrame();
    return 0;
}
