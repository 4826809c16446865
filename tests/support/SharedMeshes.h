// Access to ../shared/meshes (path from CMake). Tests call requireSharedMesh() and return
// when it gives an empty path: the message makes ctest report the test as skipped.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace mrmesh::test {

inline std::filesystem::path sharedMeshesDir() {
    return MRMESH_SHARED_MESHES_DIR;
}

// The full path of a shared mesh, or an empty path (after printing MRMESH_SKIPPED) when absent.
inline std::string requireSharedMesh(const std::string& name) {
    std::filesystem::path p = sharedMeshesDir() / name;
    if (!std::filesystem::exists(p)) {
        MESSAGE("MRMESH_SKIPPED: shared mesh " << p.string() << " is absent");
        return {};
    }
    return p.string();
}

inline std::filesystem::path sourceDir() {
    return MRMESH_SOURCE_DIR;
}
inline std::string cliPath() {
    return MRMESH_CLI_PATH;
}

} // namespace mrmesh::test
