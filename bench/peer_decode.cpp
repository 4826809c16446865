// In-process decode time of one compressed file, for bench/peers/run.py's per-triangle decoder
// comparison: an .mrm byte prefix (readMrm of the prefix plus the adaptive decode a renderer
// runs: synthesis, triangulation, positions and indices; no normals, since Draco's decode
// gives none either) or a .drc (draco::Decoder into a draco::Mesh). Best of the repetitions,
// one thread, the file already in memory, with glibc's heap kept warm (see main).
// Usage: peer-decode FILE.mrm|FILE.drc [repetitions] [prefix-bytes]; prints one JSON object.
#include "codec/decode/Decoder.h"
#include "format/MrmReader.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <string>
#include <vector>

using namespace mrmesh;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from) {
    return std::chrono::duration<double>(Clock::now() - from).count();
}

// Returns the best time and the triangles decoded, or a negative time on failure.
double timeMrm(const std::vector<std::uint8_t>& bytes, int repetitions, double& triangles) {
    double best = 1e30;
    std::vector<float> positions;
    std::vector<std::uint32_t> indices;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = Clock::now();
        format::MrmFile file;
        if (!format::readMrm(bytes.data(), bytes.size(), file).ok()) return -1;
        decode::LodDecoder d;
        if (!d.prepare(file, decode::LodRequest{}).ok()) return -1;
        positions.resize(3 * d.vertexCount());
        indices.resize(3 * d.triangleCount());
        d.writePositions(positions.data());
        d.writeIndices(indices.data());
        best = std::min(best, seconds(start));
    }
    triangles = double(indices.size() / 3);
    return best;
}

double timeDraco(const std::vector<std::uint8_t>& bytes, int repetitions, double& triangles) {
    double best = 1e30;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = Clock::now();
        draco::DecoderBuffer in;
        in.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&in);
        if (!decoded.ok()) return -1;
        best = std::min(best, seconds(start));
        triangles = double(decoded.value()->num_faces());
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: peer-decode FILE.mrm|FILE.drc [repetitions] [prefix-bytes]\n");
        return 2;
    }
    // glibc returns the top of the heap to the kernel whenever a free leaves more than 128 KB
    // there, so every repetition of a decode that allocates a few MB and frees them all pays
    // its first-touch page faults again (4-5 us per page on this VM: most of a decode's time).
    // Draco's larger blocks are mmapped, and freeing them raises both thresholds, so Draco
    // alone ran warm. The same fixed thresholds for both put them on the steady-state footing
    // of a renderer that keeps decoding levels of detail.
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    const std::string path = argv[1];
    const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (argc > 3) bytes.resize(std::min<std::size_t>(bytes.size(), std::strtoull(argv[3], nullptr, 10)));
    const bool drc = path.size() > 4 && path.substr(path.size() - 4) == ".drc";
    double triangles = 0;
    const double t = drc ? timeDraco(bytes, repetitions, triangles) : timeMrm(bytes, repetitions, triangles);
    if (t < 0) {
        std::fprintf(stderr, "%s: decode failed\n", path.c_str());
        return 1;
    }
    std::printf(
        "{\"file\": \"%s\", \"bytes\": %zu, \"triangles\": %.0f, \"ms\": %.4f, \"ns_per_triangle\": %.2f}\n",
        path.c_str(), bytes.size(), triangles, 1e3 * t, 1e9 * t / std::max(triangles, 1.0));
    return 0;
}
