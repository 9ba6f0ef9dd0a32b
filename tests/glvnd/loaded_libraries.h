#pragma once
// What LD_DEBUG=libs says a program loaded: the path of every library whose initialiser ran ("calling
// init: PATH"), so that a test can tell which libGL.so.1 and which vendor library drew.

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace swgl::test {

inline std::vector<std::filesystem::path> initialisedLibraries(const std::string& ldDebugOutput) {
    std::vector<std::filesystem::path> paths;
    std::istringstream lines(ldDebugOutput);
    const std::string marker = "calling init: ";
    for (std::string line; std::getline(lines, line);)
        if (const size_t at = line.find(marker); at != std::string::npos)
            paths.push_back(std::filesystem::path(line.substr(at + marker.size())).lexically_normal());
    return paths;
}

// The folder (lexically normal: "glvnd/../" resolved, symbolic links kept, since the soname is the
// link's name) the library called `fileName` was loaded from, or "" if it was not loaded.
inline std::string folderOf(const std::vector<std::filesystem::path>& paths, const std::string& fileName) {
    for (const std::filesystem::path& path : paths)
        if (path.filename() == fileName) return path.parent_path().string();
    return "";
}

inline std::string canonicalFolder(const std::string& folder) {
    return std::filesystem::path(folder).lexically_normal().string();
}

} // namespace swgl::test
