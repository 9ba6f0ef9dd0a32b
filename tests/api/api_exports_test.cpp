// Export coverage of the built libraries, through dlopen/dlsym as a program would see them: every
// GL 1.0-1.5 entry point resolves through each soname, OSMesaGetProcAddress knows them, and the
// core library exports nothing but the C API.
#include "generated/entry_point_lists.h"

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace {

using ProcAddressFunction = void (*(*)(const char*))();

const std::string libDir = SWGL_LIB_DIR;
const char* const publicLibraries[] = {"libOSMesa.so.8", "libGL.so.1", "libOpenGL.so.0"};

struct LibraryCloser {
    void operator()(void* handle) const { dlclose(handle); }
};
using LibraryHandle = std::unique_ptr<void, LibraryCloser>;

LibraryHandle openLibrary(const std::string& fileName) {
    // RTLD_NOW: a missing symbol the library itself needs fails here, as it would for a program.
    return LibraryHandle(dlopen((libDir + "/" + fileName).c_str(), RTLD_NOW | RTLD_LOCAL));
}

std::string lastDlError() {
    const char* message = dlerror();
    return message ? message : "(no dlerror)";
}

class PublicLibrary : public testing::TestWithParam<const char*> {};

TEST_P(PublicLibrary, ResolvesEveryGl1xEntryPoint) {
    LibraryHandle library = openLibrary(GetParam());
    ASSERT_NE(library, nullptr) << lastDlError();
    std::vector<std::string> missing;
    for (const auto& entryPoint : swgl::test::coreEntryPoints)
        if (dlsym(library.get(), entryPoint.name) == nullptr) missing.push_back(entryPoint.name);
    EXPECT_TRUE(missing.empty()) << missing.size()
                                 << " GL 1.x entry points missing, first: " << missing.front();
}

INSTANTIATE_TEST_SUITE_P(Sonames, PublicLibrary, testing::ValuesIn(publicLibraries),
                         [](const testing::TestParamInfo<const char*>& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

class OsmesaGetProcAddress : public testing::Test {
  protected:
    void SetUp() override {
        library = openLibrary("libOSMesa.so.8");
        ASSERT_NE(library, nullptr) << lastDlError();
        getProcAddress = reinterpret_cast<ProcAddressFunction>(dlsym(library.get(), "OSMesaGetProcAddress"));
        ASSERT_NE(getProcAddress, nullptr) << "OSMesaGetProcAddress is not exported";
    }
    LibraryHandle library;
    ProcAddressFunction getProcAddress = nullptr;
};

TEST_F(OsmesaGetProcAddress, KnowsEveryGl1xEntryPointAtItsExportedAddress) {
    for (const auto& entryPoint : swgl::test::coreEntryPoints) {
        void (*address)() = getProcAddress(entryPoint.name);
        EXPECT_NE(address, nullptr) << entryPoint.name;
        EXPECT_EQ(reinterpret_cast<void*>(address), dlsym(library.get(), entryPoint.name)) << entryPoint.name;
    }
}

TEST_F(OsmesaGetProcAddress, EveryOsmesaFunctionIsExported) {
    for (const char* name : swgl::test::osmesaEntryPoints)
        EXPECT_NE(dlsym(library.get(), name), nullptr) << name;
}

TEST_F(OsmesaGetProcAddress, KnowsEveryOsmesaFunction) {
    for (const char* name : swgl::test::osmesaEntryPoints)
        EXPECT_NE(getProcAddress(name), nullptr) << name;
}

TEST_F(OsmesaGetProcAddress, ReturnsNullForUnknownNames) {
    EXPECT_EQ(getProcAddress("glSwglNoSuchEntryPoint"), nullptr);
    EXPECT_EQ(getProcAddress("OSMesaNoSuchFunction"), nullptr);
    EXPECT_EQ(getProcAddress(""), nullptr);
}

// The dynamic symbols libswgl.so.0 defines, as `nm -D --defined-only` lists them.
std::vector<std::string> definedDynamicSymbols(const std::string& path) {
    std::vector<std::string> names;
    const std::string command = "nm -D --defined-only --format=posix '" + path + "' 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return names;
    char line[4096];
    while (fgets(line, sizeof line, pipe)) {
        std::string text = line;
        names.push_back(text.substr(0, text.find(' '))); // posix format: "name type value size"
    }
    pclose(pipe);
    return names;
}

bool hasPublicPrefix(const std::string& name) {
    for (const char* prefix : {"gl", "OSMesa", "egl"}) // "gl" covers glX
        if (name.rfind(prefix, 0) == 0) return true;
    return false;
}

// The scan must be able to see C++ symbols, or the next test would pass vacuously.
TEST(CoreLibrary, SymbolScanSeesCppSymbolsOfLibstdcxx) {
    Dl_info info{};
    ASSERT_NE(dladdr(reinterpret_cast<void*>(&std::terminate), &info), 0);
    const std::vector<std::string> symbols = definedDynamicSymbols(info.dli_fname);
    EXPECT_TRUE(std::any_of(symbols.begin(), symbols.end(), [](const std::string& n) {
        return n.rfind("_Z", 0) == 0;
    })) << info.dli_fname;
}

TEST(CoreLibrary, ExportsOnlyTheCApi) {
    const std::vector<std::string> symbols = definedDynamicSymbols(libDir + "/libswgl.so.0");
    ASSERT_GE(symbols.size(), std::size(swgl::test::coreEntryPoints)) << "nm found too few symbols";
    for (const std::string& name : symbols) {
        EXPECT_NE(name.rfind("_Z", 0), 0u) << "C++ symbol exported: " << name;
        EXPECT_TRUE(hasPublicPrefix(name)) << "non-API symbol exported: " << name;
    }
}

} // namespace
