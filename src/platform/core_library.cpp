// The core shared library's own translation unit. Everything it exports comes from the api and
// platform libraries linked in whole; this file only gives the target a source of its own.
namespace swgl {
const char* coreLibraryName() {
    return "libswgl.so.0";
}
} // namespace swgl
