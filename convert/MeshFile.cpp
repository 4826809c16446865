// readMeshFile and writeMeshFile: the file side of the readers and writers.
#include "convert/DracoEncode.h"
#include "convert/GltfWriter.h"
#include "convert/MeshIO.h"
#include "convert/MeshWriters.h"
#include "mesh/Error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

namespace mrmesh {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

} // namespace

std::vector<std::uint8_t> readFileBytes(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throwIoError(path, "is a directory");
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
    if (!f) throwIoError(path, std::string("cannot open: ") + std::strerror(errno));
    // Read in chunks rather than trusting a size taken beforehand: the file may be a pipe or
    // change while it is read. The limit is enforced on what was actually read.
    std::vector<std::uint8_t> bytes;
    std::uint64_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxMeshFileBytes)
        throwIoError(path, "file of " + std::to_string(size) + " bytes is larger than the limit of " +
                               std::to_string(kMaxMeshFileBytes) + " bytes");
    if (!ec) bytes.reserve(std::size_t(size));
    std::uint8_t chunk[1 << 16];
    for (;;) {
        std::size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
        if (n > 0) {
            if (bytes.size() + n > kMaxMeshFileBytes)
                throwIoError(path, "file is larger than the limit of " + std::to_string(kMaxMeshFileBytes) +
                                       " bytes");
            bytes.insert(bytes.end(), chunk, chunk + n);
        }
        if (n < sizeof chunk) {
            if (std::ferror(f.get())) throwIoError(path, std::string("read failed: ") + std::strerror(errno));
            break;
        }
    }
    return bytes;
}

ImportedMesh readMeshFile(const std::string& path) {
    MeshFileFormat format = meshFormatFromPath(path);
    if (!canReadMeshFormat(format))
        throw Error(ErrorKind::Usage,
                    path + ": unknown mesh file extension (expected .obj .ply .off .stl .gltf .glb .drc)");
    std::vector<std::uint8_t> bytes = readFileBytes(path);
    std::span<const std::uint8_t> data(bytes);
    std::string baseDir = std::filesystem::path(path).parent_path().string();
    switch (format) {
    case MeshFileFormat::Obj:
        return readObj(data, path);
    case MeshFileFormat::Ply:
        return readPly(data, path);
    case MeshFileFormat::Off:
        return readOff(data, path);
    case MeshFileFormat::Stl:
        return readStl(data, path);
    case MeshFileFormat::Gltf:
        return readGltf(data, path, baseDir);
    case MeshFileFormat::Glb:
        return readGlb(data, path, baseDir);
    case MeshFileFormat::Drc:
        return readDrc(data, path);
    case MeshFileFormat::Unknown:
        break;
    }
    throw Error(ErrorKind::Usage, path + ": unknown mesh file extension");
}

void writeFileBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throwIoError(path, std::string("cannot create: ") + std::strerror(errno));
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    int writeErrno = errno;
    if (std::fclose(f) != 0 && ok) {
        ok = false;
        writeErrno = errno;
    }
    if (!ok) throwIoError(path, std::string("write failed: ") + std::strerror(writeErrno));
}

void writeMeshFile(const std::string& path, const TriangleMesh& mesh, const std::string& name) {
    MeshFileFormat format = meshFormatFromPath(path);
    std::vector<std::uint8_t> bytes;
    switch (format) {
    case MeshFileFormat::Obj:
        bytes = encodeObj(mesh);
        break;
    case MeshFileFormat::Ply:
        bytes = encodePly(mesh);
        break;
    case MeshFileFormat::Off:
        bytes = encodeOff(mesh);
        break;
    case MeshFileFormat::Drc:
        bytes = encodeDrc(mesh);
        break;
    case MeshFileFormat::Glb:
    case MeshFileFormat::Gltf: {
        GltfDocument document;
        document.nodeName = name.empty() ? std::filesystem::path(path).stem().string() : name;
        document.binary = format == MeshFileFormat::Glb;
        document.levels.push_back(gltfLevelFromMesh(mesh));
        bytes = encodeGltf(document);
        break;
    }
    default:
        throw Error(ErrorKind::Usage,
                    path + ": cannot write this format (expected .obj .ply .off .drc .glb .gltf)");
    }
    writeFileBytes(path, bytes);
}

} // namespace mrmesh
