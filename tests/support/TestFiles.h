// Scratch folders and JSON files for the tests that run the CLI.
#pragma once

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mrmesh::test {

// A folder of this test process (one per prefix), created on first use.
inline std::filesystem::path scratchDir(const std::string& prefix) {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("mrmesh_" + prefix + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

inline nlohmann::json readJsonFile(const std::filesystem::path& p) {
    std::ifstream f(p);
    return nlohmann::json::parse(f);
}

} // namespace mrmesh::test
