// A main() for the fuzz targets without libFuzzer: runs every file named, or found in the
// directories named (recursively, in sorted order, dotfiles skipped), through
// LLVMFuzzerTestOneInput once. A missing directory counts as empty, so a target without past
// crashes needs no placeholder. A crash, sanitizer report or escaping exception ends the
// process abnormally, which fails the ctest test; the file being run is printed first so the
// failing input is named.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputsOf(const fs::path& root) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_regular_file(root, ec)) return {root};
    if (!fs::is_directory(root, ec)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

int main(int argc, char** argv) {
    std::size_t runs = 0;
    for (int a = 1; a < argc; ++a) {
        for (const fs::path& file : inputsOf(argv[a])) {
            std::ifstream in(file, std::ios::binary);
            if (!in) {
                std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
                return 2;
            }
            const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), text.size());
            // A heap block of exactly the input's size, as libFuzzer passes it, so that
            // AddressSanitizer flags a read one past the end.
            const std::unique_ptr<std::uint8_t[]> exact(
                new std::uint8_t[std::max<std::size_t>(text.size(), 1)]);
            std::copy(text.begin(), text.end(), exact.get());
            LLVMFuzzerTestOneInput(exact.get(), text.size());
            ++runs;
        }
    }
    std::printf("replay: %zu inputs ran cleanly\n", runs);
    return 0;
}
