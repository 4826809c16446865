// Scratch folders and JSON files for the tests that run the CLI.
#pragma once

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace mrmesh::test {

// A folder of this test process (one per prefix), created on first use.
inline std::filesystem::path scratchDir(const std::string& prefix) {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("mrmesh_" + prefix + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

// A sample mesh shipped in data/.
inline std::string sample(const char* name) {
    return std::string(MRMESH_SOURCE_DIR) + "/data/" + name;
}

// A whole text file.
inline std::string readText(const std::filesystem::path& p) {
    std::ifstream f(p);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// s as one POSIX shell word.
inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline nlohmann::json readJsonFile(const std::filesystem::path& p) {
    std::ifstream f(p);
    return nlohmann::json::parse(f);
}

} // namespace mrmesh::test
