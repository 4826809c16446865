// Debian's draco_decoder (package draco), the reference client of Draco bitstreams: tests
// hand it what mrmesh writes instead of trusting mrmesh's own Draco reader.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mrmesh::test {

// The draco_decoder on PATH, or "" (tests then skip with MRMESH_SKIPPED).
inline std::string dracoDecoderPath() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::filesystem::path candidate = std::filesystem::path(dir) / "draco_decoder";
        if (!dir.empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    }
    return "";
}

// draco_decoder -i in -o out (.obj keeps texture coordinates, .ply is binary float); its exit
// code. The scratch paths tests use have no characters a shell would interpret.
inline int runDracoDecoder(const std::filesystem::path& in, const std::filesystem::path& out) {
    const std::string command =
        "'" + dracoDecoderPath() + "' -i '" + in.string() + "' -o '" + out.string() + "' > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace mrmesh::test
