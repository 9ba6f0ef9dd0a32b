// The generated proc table and stubs, linked straight from their sources (no context module): this
// test supplies swgl::context::recordError itself to observe what a stub records, and a strong
// glFinish to show that a hand-written definition overrides the weak stub alias.
#include "api/proc_table.h"
#include "generated/entry_point_lists.h"

#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace {
std::vector<unsigned int> recordedErrors;
bool finishCalled = false;
} // namespace

namespace swgl::context {
void recordError(unsigned int glErrorCode) {
    recordedErrors.push_back(glErrorCode);
}
} // namespace swgl::context

extern "C" void glFinish() {
    finishCalled = true;
}

namespace {

using swgl::api::findProc;
using swgl::api::procCount;
using swgl::api::procTable;

TEST(ProcTable, IsSortedAndUnique) {
    ASSERT_GT(procCount(), 2000); // gl.xml's api="gl" commands: ~3000
    for (int i = 1; i < procCount(); ++i)
        ASSERT_LT(std::strcmp(procTable()[i - 1].name, procTable()[i].name), 0) << procTable()[i].name;
}

TEST(ProcTable, FindsEveryEntryByName) {
    for (int i = 0; i < procCount(); ++i)
        ASSERT_EQ(findProc(procTable()[i].name), &procTable()[i]) << procTable()[i].name;
}

TEST(ProcTable, RejectsUnknownNames) {
    EXPECT_EQ(findProc("glSwglNoSuchEntryPoint"), nullptr);
    EXPECT_EQ(findProc("glBegi"), nullptr);
    EXPECT_EQ(findProc("glBeginX"), nullptr);
    EXPECT_EQ(findProc(""), nullptr);
    EXPECT_EQ(findProc(nullptr), nullptr);
}

TEST(ProcTable, TagsGl1xVersions) {
    EXPECT_EQ(findProc("glBegin")->version, 10);
    EXPECT_EQ(findProc("glBindTexture")->version, 11);
    EXPECT_EQ(findProc("glTexImage3D")->version, 12);
    EXPECT_EQ(findProc("glActiveTexture")->version, 13);
    EXPECT_EQ(findProc("glBlendColor")->version, 14);
    EXPECT_EQ(findProc("glBindBuffer")->version, 15);
    EXPECT_EQ(findProc("glCreateShader")->version, 0);
    EXPECT_EQ(findProc("glActiveTextureARB")->version, 0);
}

TEST(ProcTable, ListsEveryGl1xEntryPointWithItsVersion) {
    int tagged = 0;
    for (int i = 0; i < procCount(); ++i)
        tagged += procTable()[i].version != 0;
    EXPECT_EQ(tagged, static_cast<int>(std::size(swgl::test::coreEntryPoints)));
    for (const auto& entryPoint : swgl::test::coreEntryPoints) {
        const swgl::api::ProcEntry* entry = findProc(entryPoint.name);
        ASSERT_NE(entry, nullptr) << entryPoint.name;
        EXPECT_EQ(entry->version, entryPoint.version) << entryPoint.name;
    }
}

TEST(Stubs, RecordInvalidOperationAndReturnZero) {
    recordedErrors.clear();
    glBegin(GL_TRIANGLES);
    EXPECT_EQ(glIsList(7), GL_FALSE);
    EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
    EXPECT_EQ(recordedErrors, (std::vector<unsigned int>{0x0502, 0x0502, 0x0502}));
    EXPECT_FALSE(isImplemented(*findProc("glBegin")));
}

TEST(Stubs, AreOverriddenByStrongDefinitions) {
    const swgl::api::ProcEntry* finish = findProc("glFinish");
    ASSERT_NE(finish, nullptr);
    EXPECT_TRUE(isImplemented(*finish));
    EXPECT_EQ(finish->address, reinterpret_cast<void (*)()>(&glFinish));
    recordedErrors.clear();
    finishCalled = false;
    reinterpret_cast<void (*)()>(finish->address)();
    EXPECT_TRUE(finishCalled);
    EXPECT_TRUE(recordedErrors.empty());
}

} // namespace
