// Decoder speed on one thread: full-resolution synthesis (uniform K^J) and the adaptive decode
// of a whole file, against Draco's decoder on the same output mesh, per output triangle.
// Usage: decode-speed FILE.mrm [repetitions] [--no-draco]; prints one JSON object. --no-draco
// skips the Draco side (its encode dwarfs our decode in a profile).
#include "codec/decode/Decoder.h"
#include "format/MrmReader.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace mrmesh;

namespace {

double seconds(std::chrono::steady_clock::time_point from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

struct Output {
    std::vector<float> positions, normals;
    std::vector<std::uint32_t> indices;
};

// The whole decode a renderer would run: synthesis, triangulation, normals, into buffers.
double timeDecode(const format::MrmFile& file, const decode::LodRequest& request, bool adaptive,
                  int repetitions, Output& out) {
    double best = 1e30;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = std::chrono::steady_clock::now();
        decode::LodDecoder d;
        decode::DecodeOptions options;
        options.adaptive = adaptive;
        if (!d.prepare(file, request, options).ok()) return -1;
        out.positions.resize(3 * d.vertexCount());
        out.normals.resize(3 * d.vertexCount());
        out.indices.resize(3 * d.triangleCount());
        d.writePositions(out.positions.data());
        d.writeIndices(out.indices.data());
        d.writeNormals(out.normals.data());
        best = std::min(best, seconds(start));
    }
    return best;
}

double timeDraco(const Output& o, int repetitions) {
    draco::Mesh mesh;
    const std::uint32_t n = std::uint32_t(o.positions.size() / 3);
    mesh.set_num_points(n);
    draco::GeometryAttribute position;
    position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3,
                  0);
    const int id = mesh.AddAttribute(position, true, n);
    for (std::uint32_t v = 0; v < n; ++v)
        mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(v), &o.positions[3 * v]);
    for (std::size_t t = 0; t < o.indices.size(); t += 3)
        mesh.AddFace({draco::PointIndex(o.indices[t]), draco::PointIndex(o.indices[t + 1]),
                      draco::PointIndex(o.indices[t + 2])});
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
    draco::EncoderBuffer buffer;
    if (!encoder.EncodeMeshToBuffer(mesh, &buffer).ok()) return -1;
    double best = 1e30;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = std::chrono::steady_clock::now();
        draco::DecoderBuffer in;
        in.Init(buffer.data(), buffer.size());
        draco::Decoder decoder;
        auto decoded = decoder.DecodeMeshFromBuffer(&in);
        if (!decoded.ok()) return -1;
        best = std::min(best, seconds(start));
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: decode-speed FILE.mrm [repetitions] [--no-draco]\n");
        return 2;
    }
    const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
    const bool draco = !(argc > 3 && std::string(argv[3]) == "--no-draco");
    std::ifstream in(argv[1], std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    format::MrmFile file;
    if (format::Status s = format::readMrm(bytes.data(), bytes.size(), file); !s.ok()) {
        std::fprintf(stderr, "%s: %s\n", argv[1], s.message.c_str());
        return 2;
    }
    decode::LodRequest full;
    full.mode = decode::LodMode::Level;
    full.level = file.header.levels;
    std::printf("{\"file\": \"%s\", \"bytes\": %zu, \"modes\": [", argv[1], bytes.size());
    const char* sep = "";
    for (int mode = 0; mode < 2; ++mode) {
        Output o;
        const double t = mode == 0 ? timeDecode(file, full, false, repetitions, o)
                                   : timeDecode(file, decode::LodRequest{}, true, repetitions, o);
        const double triangles = double(o.indices.size() / 3);
        const double dracoTime = draco ? timeDraco(o, repetitions) : -1;
        std::printf("%s{\"name\": \"%s\", \"triangles\": %.0f, \"ms\": %.4f, \"mtri_per_s\": %.2f, "
                    "\"draco_ms\": %.4f, "
                    "\"draco_mtri_per_s\": %.2f}",
                    sep, mode == 0 ? "uniform K^J" : "adaptive, whole file", triangles, 1e3 * t,
                    triangles / t / 1e6, 1e3 * dracoTime, triangles / dracoTime / 1e6);
        sep = ", ";
    }
    std::printf("]}\n");
    return 0;
}
