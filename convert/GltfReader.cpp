// glTF 2.0 (.gltf and .glb) import: tinygltf parses the JSON and loads the buffers; this file
// re-validates everything it reads from them (tinygltf checks indices and ranges only in
// part), walks the scene's node hierarchy and merges every triangle primitive into one mesh.
//
// Semantics:
//  - The scene is the default scene, else scene 0. A file without scenes contributes every
//    root node (a node that is nobody's child), in index order.
//  - Node transforms (matrix or TRS) are composed in double and applied to positions. A
//    transform with a negative determinant mirrors the geometry, so the triangle winding is
//    reversed to keep the surface's orientation.
//  - Modes TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN become triangles; points and lines
//    primitives are skipped with a note. A mesh used by several nodes appears once per node.
//  - KHR_draco_mesh_compression primitives are decoded here with Draco (see
//    TinyGltfImplementation.cpp for why not by tinygltf).
//  - Skins, animations and morph targets are ignored: positions are the bind pose placed by
//    the node transforms.
//  - POSITION must be FLOAT VEC3 (sparse substitution is applied); quantized positions and
//    required meshopt compression are refused. The node graph must be a forest, as the
//    spec demands.
//  - verticesRead counts each instanced primitive's vertices as stored (Draco: its points),
//    facesRead the triangles produced.
#include "convert/DracoMesh.h"
#include "convert/GltfPrepass.h"
#include "convert/MeshIO.h"
#include "convert/TinyGltf.h"
#include "mesh/Error.h"
#include "mesh/MessageText.h"

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string_view>

namespace mrmesh {

namespace {

using u128 = unsigned __int128;

// Instancing can multiply the stored geometry without bound; the merged mesh stays within
// the size of the largest file mrmesh reads.
constexpr std::uint64_t kMaxOutputBytes = kMaxMeshFileBytes;

// ---- file access for external buffers ----

struct FileContext {
    std::string baseDir;
    std::string failedPath; // set when an external file could not be found or read
};

// tinygltf also looks in the current directory; a buffer must come from beside the file.
bool fileExists(const std::string& path, void* user) {
    auto* ctx = static_cast<FileContext*>(user);
    if (!ctx->baseDir.empty() && path.rfind(ctx->baseDir, 0) != 0) return false;
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return true;
    ctx->failedPath = path;
    return false;
}

std::string expandFilePath(const std::string& path, void*) {
    return path;
}

// Only regular files of bounded size: a FIFO or device named by a hostile URI would hang or
// exhaust memory.
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* ctx = static_cast<FileContext*>(user);
    auto fail = [&](const std::string& what) {
        ctx->failedPath = path;
        if (err) *err += what;
        return false;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return fail("not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return fail(ec.message());
    if (size > kMaxMeshFileBytes) return fail("file too large");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("cannot open");
    out->resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size)))
        return fail("read failed");
    return true;
}

bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
}

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
    return true;
}

// tinygltf's first error line, which may quote the file: a JSON syntax error passes on the
// parser's "last read: '...'", the whole token read so far (raw bytes when they are not
// UTF-8), and other errors can name URIs or keys. Quotes are cut as every quoted input is.
std::string tinygltfError(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    if (line.empty()) return "unknown tinygltf error";
    const std::string lastRead = "last read: '";
    const std::size_t at = line.find(lastRead);
    if (at == std::string::npos) return excerptForMessage(line, 240);
    const std::size_t from = at + lastRead.size();
    std::string_view token = std::string_view(line).substr(from);
    if (!token.empty() && token.back() == '\'') token.remove_suffix(1);
    return excerptForMessage(line.substr(0, from), 240) + excerptForMessage(token) + "'";
}

tinygltf::Model loadModel(std::span<const std::uint8_t> bytes, bool binary, const std::string& name,
                          const std::string& baseDir) {
    // tinygltf takes the size as unsigned int.
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throwParseError(name, "file too large for glTF");

    FileContext ctx{baseDir, {}};
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
    loader.SetImageLoader(&ignoreImage, nullptr);

    tinygltf::Model model;
    std::string err, warn;
    const auto* data = reinterpret_cast<const char*>(bytes.data());
    const auto size = static_cast<unsigned int>(bytes.size());
    bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), size, baseDir)
                     : loader.LoadASCIIFromString(&model, &err, &warn, data, size, baseDir);
    if (!ok) {
        if (!ctx.failedPath.empty())
            throwIoError(name, "cannot read external buffer " + excerptForMessage(ctx.failedPath, 240) +
                                   ": " + tinygltfError(err));
        throwParseError(name, "invalid glTF: " + tinygltfError(err));
    }
    return model;
}

// ---- transforms ----

// Column-major 4x4, as glTF stores matrices.
using Mat4 = std::array<double, 16>;

constexpr Mat4 kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    return r;
}

Vec3 transformPoint(const Mat4& m, const Vec3& p) {
    return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
            m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}

double linearDeterminant(const Mat4& m) {
    return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
           m[8] * (m[1] * m[6] - m[5] * m[2]);
}

void requireFinite(const std::vector<double>& values, const std::string& name, const std::string& what) {
    for (double v : values)
        if (!std::isfinite(v)) throwParseError(name, what + " has a non-finite value");
}

Mat4 localTransform(const tinygltf::Node& node, std::size_t index, const std::string& name) {
    const std::string label = "node " + std::to_string(index);
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16) throwParseError(name, label + ": matrix must have 16 numbers");
        requireFinite(node.matrix, name, label + " matrix");
        Mat4 m;
        std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
        return m;
    }
    auto checkSize = [&](const std::vector<double>& v, std::size_t n, const char* what) {
        if (!v.empty() && v.size() != n)
            throwParseError(name, label + ": " + what + " must have " + std::to_string(n) + " numbers");
        requireFinite(v, name, label + " " + what);
    };
    checkSize(node.translation, 3, "translation");
    checkSize(node.rotation, 4, "rotation");
    checkSize(node.scale, 3, "scale");

    Vec3 t = node.translation.empty() ? Vec3{}
                                      : Vec3{node.translation[0], node.translation[1], node.translation[2]};
    Vec3 s = node.scale.empty() ? Vec3{1, 1, 1} : Vec3{node.scale[0], node.scale[1], node.scale[2]};
    double x = 0, y = 0, z = 0, w = 1;
    if (!node.rotation.empty()) {
        x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
        // Exporters write unit quaternions rounded to float; renormalising keeps the
        // rotation free of a spurious scale.
        const double len = std::sqrt(x * x + y * y + z * z + w * w);
        if (!(len > 0)) throwParseError(name, label + ": rotation quaternion is zero");
        x /= len, y /= len, z /= len, w /= len;
    }
    // M = T * R * S, columns are the rotated axes scaled.
    const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                         2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                         2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
    Mat4 m = kIdentity;
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[c * 3 + row] * s[c];
    m[12] = t.x, m[13] = t.y, m[14] = t.z;
    return m;
}

// ---- accessors ----

struct ByteRange {
    const std::uint8_t* data = nullptr;
    std::uint64_t size = 0;
};

ByteRange bufferViewBytes(const tinygltf::Model& model, int viewIndex, const std::string& name,
                          const std::string& who) {
    if (viewIndex < 0 || std::size_t(viewIndex) >= model.bufferViews.size())
        throwParseError(name, who + ": bufferView " + std::to_string(viewIndex) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(viewIndex)];
    const std::string label = "bufferView " + std::to_string(viewIndex);
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        throwParseError(name, label + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& buffer = model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
        throwParseError(name, label + ": bytes " + std::to_string(view.byteOffset) + " + " +
                                  std::to_string(view.byteLength) + " lie outside buffer " +
                                  std::to_string(view.buffer) + " of " + std::to_string(buffer.size()) +
                                  " bytes");
    return {buffer.data() + view.byteOffset, view.byteLength};
}

struct Elements {
    const std::uint8_t* data = nullptr;
    std::uint64_t stride = 0;
    std::uint64_t count = 0;
    const std::uint8_t* at(std::uint64_t i) const { return data + i * stride; }
};

// `count` elements of `elementSize` bytes starting `offset` bytes into a bufferView, with
// the view's stride (tightly packed when it has none).
Elements viewElements(const tinygltf::Model& model, int viewIndex, std::uint64_t offset, std::uint64_t count,
                      std::uint64_t elementSize, bool allowStride, const std::string& name,
                      const std::string& who) {
    ByteRange bytes = bufferViewBytes(model, viewIndex, name, who);
    std::uint64_t stride = elementSize;
    if (allowStride) {
        const std::uint64_t declared = model.bufferViews[std::size_t(viewIndex)].byteStride;
        if (declared != 0) {
            if (declared < elementSize)
                throwParseError(name, who + ": byteStride " + std::to_string(declared) +
                                          " is smaller than its element size " + std::to_string(elementSize));
            stride = declared;
        }
    }
    if (count > 0) {
        const u128 end = u128(offset) + u128(stride) * (count - 1) + elementSize;
        if (end > bytes.size)
            throwParseError(name, who + ": " + std::to_string(count) + " elements from byte " +
                                      std::to_string(offset) + " need more than the " +
                                      std::to_string(bytes.size) + " bytes of bufferView " +
                                      std::to_string(viewIndex));
    }
    return {bytes.data + offset, stride, count};
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index, const std::string& name,
                                     const std::string& who) {
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        throwParseError(name, who + ": accessor " + std::to_string(index) + " does not exist");
    return model.accessors[std::size_t(index)];
}

std::uint64_t indexComponentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return 4;
    default:
        return 0;
    }
}

std::uint32_t readIndex(const std::uint8_t* p, std::uint64_t size) {
    if (size == 1) return *p;
    if (size == 2) {
        std::uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    }
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

Vec3 readFloat3(const std::uint8_t* p) {
    float f[3];
    std::memcpy(f, p, sizeof f);
    return {f[0], f[1], f[2]};
}

std::vector<Vec3> readPositions(const tinygltf::Model& model, int accessorIndex, const std::string& name) {
    const std::string who = "POSITION accessor " + std::to_string(accessorIndex);
    const tinygltf::Accessor& acc = accessorAt(model, accessorIndex, name, "POSITION");
    if (acc.type != TINYGLTF_TYPE_VEC3) throwParseError(name, who + ": type is not VEC3");
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
        throwParseError(name, who + ": componentType " + std::to_string(acc.componentType) +
                                  " is not FLOAT (quantized positions are not supported)");
    if (acc.normalized) throwParseError(name, who + ": a FLOAT accessor cannot be normalized");
    // An accessor without a bufferView is all zeros: its count is backed by no bytes, so a
    // hostile one could demand any allocation.
    if (acc.bufferView < 0) throwParseError(name, who + ": has no bufferView (not supported)");

    Elements e = viewElements(model, acc.bufferView, acc.byteOffset, acc.count, 12, true, name, who);
    std::vector<Vec3> positions(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) positions[i] = readFloat3(e.at(i));

    if (acc.sparse.isSparse) {
        const auto& sparse = acc.sparse;
        if (sparse.count < 0 || std::uint64_t(sparse.count) > acc.count)
            throwParseError(name, who + ": sparse count " + std::to_string(sparse.count) + " exceeds count " +
                                      std::to_string(acc.count));
        const std::uint64_t indexSize = indexComponentSize(sparse.indices.componentType);
        if (indexSize == 0) throwParseError(name, who + ": sparse indices componentType is not unsigned");
        if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
            throwParseError(name, who + ": negative sparse byteOffset");
        const std::uint64_t n = std::uint64_t(sparse.count);
        Elements idx =
            viewElements(model, sparse.indices.bufferView, std::uint64_t(sparse.indices.byteOffset), n,
                         indexSize, false, name, who + " sparse indices");
        Elements val = viewElements(model, sparse.values.bufferView, std::uint64_t(sparse.values.byteOffset),
                                    n, 12, false, name, who + " sparse values");
        for (std::uint64_t i = 0; i < n; ++i) {
            const std::uint32_t target = readIndex(idx.at(i), indexSize);
            if (target >= positions.size())
                throwParseError(name, who + ": sparse index " + std::to_string(target) + " is out of range");
            positions[target] = readFloat3(val.at(i));
        }
    }
    return positions;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessorIndex,
                                       std::uint64_t vertexCount, const std::string& name) {
    const std::string who = "index accessor " + std::to_string(accessorIndex);
    const tinygltf::Accessor& acc = accessorAt(model, accessorIndex, name, "indices");
    if (acc.type != TINYGLTF_TYPE_SCALAR) throwParseError(name, who + ": type is not SCALAR");
    const std::uint64_t size = indexComponentSize(acc.componentType);
    if (size == 0)
        throwParseError(name, who + ": componentType " + std::to_string(acc.componentType) +
                                  " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    if (acc.sparse.isSparse) throwParseError(name, who + ": sparse indices are not supported");
    if (acc.bufferView < 0) throwParseError(name, who + ": has no bufferView (not supported)");

    Elements e = viewElements(model, acc.bufferView, acc.byteOffset, acc.count, size, true, name, who);
    std::vector<std::uint32_t> indices(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i) {
        const std::uint32_t v = readIndex(e.at(i), size);
        if (v >= vertexCount)
            throwParseError(name, who + ": index " + std::to_string(v) + " at " + std::to_string(i) +
                                      " is not below the vertex count " + std::to_string(vertexCount));
        indices[i] = v;
    }
    return indices;
}

// ---- primitives ----

struct PrimitiveGeometry {
    bool skipped = false; // points or lines
    bool draco = false;
    std::uint64_t leftoverIndices = 0;
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
};

std::vector<Triangle> assembleTriangles(int mode, std::uint64_t n, const std::vector<std::uint32_t>* indices,
                                        std::uint64_t& leftover) {
    auto v = [&](std::uint64_t i) { return indices ? (*indices)[i] : std::uint32_t(i); };
    std::vector<Triangle> tris;
    leftover = 0;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        tris.reserve(n / 3);
        for (std::uint64_t i = 0; i + 3 <= n; i += 3) tris.push_back({v(i), v(i + 1), v(i + 2)});
        leftover = n % 3;
    } else if (n >= 3) {
        tris.reserve(n - 2);
        for (std::uint64_t i = 0; i + 2 < n; ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // Every other strip triangle is reversed so that all share one orientation.
                if (i % 2 == 0)
                    tris.push_back({v(i), v(i + 1), v(i + 2)});
                else
                    tris.push_back({v(i), v(i + 2), v(i + 1)});
            } else {
                tris.push_back({v(i + 1), v(i + 2), v(0)});
            }
        }
    }
    return tris;
}

PrimitiveGeometry decodeDracoPrimitive(const tinygltf::Model& model, const tinygltf::Value& ext,
                                       const std::string& name, const std::string& who) {
    if (!ext.IsObject()) throwParseError(name, who + ": KHR_draco_mesh_compression is not an object");
    const tinygltf::Value& view = ext.Get("bufferView");
    const tinygltf::Value& attributes = ext.Get("attributes");
    if (!view.IsInt()) throwParseError(name, who + ": KHR_draco_mesh_compression has no bufferView");
    if (!attributes.IsObject() || !attributes.Get("POSITION").IsInt())
        throwParseError(name, who + ": KHR_draco_mesh_compression has no POSITION attribute id");
    const int positionId = attributes.Get("POSITION").GetNumberAsInt();
    if (positionId < 0) throwParseError(name, who + ": negative Draco attribute id");
    ByteRange bytes = bufferViewBytes(model, view.GetNumberAsInt(), name, who);

    PrimitiveGeometry g;
    g.draco = true;
    TriangleMesh mesh =
        decodeDracoMesh(std::span<const std::uint8_t>(bytes.data, bytes.size), name + ": " + who, positionId);
    g.positions = std::move(mesh.positions);
    g.triangles = std::move(mesh.triangles);
    return g;
}

PrimitiveGeometry readPrimitive(const tinygltf::Model& model, std::size_t meshIndex, std::size_t primIndex,
                                const std::string& name) {
    const tinygltf::Primitive& prim = model.meshes[meshIndex].primitives[primIndex];
    const std::string who = "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primIndex);
    PrimitiveGeometry g;
    if (prim.mode >= TINYGLTF_MODE_POINTS && prim.mode <= TINYGLTF_MODE_LINE_STRIP) {
        g.skipped = true;
        return g;
    }
    if (prim.mode < TINYGLTF_MODE_TRIANGLES || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
        throwParseError(name, who + ": unknown mode " + std::to_string(prim.mode));

    auto draco = prim.extensions.find("KHR_draco_mesh_compression");
    if (draco != prim.extensions.end()) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES)
            throwParseError(name, who + ": Draco compression of strips or fans is not supported");
        return decodeDracoPrimitive(model, draco->second, name, who);
    }

    auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) throwParseError(name, who + ": has no POSITION attribute");
    g.positions = readPositions(model, position->second, name);
    if (g.positions.size() >= kInvalidId) throwParseError(name, who + ": too many vertices");
    if (prim.indices >= 0) {
        std::vector<std::uint32_t> indices = readIndices(model, prim.indices, g.positions.size(), name);
        g.triangles = assembleTriangles(prim.mode, indices.size(), &indices, g.leftoverIndices);
    } else {
        g.triangles = assembleTriangles(prim.mode, g.positions.size(), nullptr, g.leftoverIndices);
    }
    return g;
}

// ---- scene walk ----

struct Instance {
    std::size_t mesh;
    Mat4 world;
};

std::vector<Instance> sceneInstances(const tinygltf::Model& model, const std::string& name,
                                     std::vector<std::string>& notes) {
    const std::size_t nodeCount = model.nodes.size();
    std::vector<int> parent(nodeCount, -1);
    for (std::size_t i = 0; i < nodeCount; ++i) {
        for (int child : model.nodes[i].children) {
            if (child < 0 || std::size_t(child) >= nodeCount)
                throwParseError(name, "node " + std::to_string(i) + ": child " + std::to_string(child) +
                                          " does not exist");
            // glTF requires a forest. Enforcing it also rules out cycles and a shared
            // subtree whose instances would multiply exponentially with depth.
            if (parent[std::size_t(child)] != -1 || std::size_t(child) == i)
                throwParseError(name, "node " + std::to_string(child) + " has more than one parent");
            parent[std::size_t(child)] = int(i);
        }
    }

    std::vector<int> roots;
    if (!model.scenes.empty()) {
        const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
        if (std::size_t(sceneIndex) >= model.scenes.size())
            throwParseError(name, "default scene " + std::to_string(sceneIndex) + " does not exist");
        std::vector<bool> seen(nodeCount, false);
        for (int root : model.scenes[std::size_t(sceneIndex)].nodes) {
            if (root < 0 || std::size_t(root) >= nodeCount)
                throwParseError(name, "scene root node " + std::to_string(root) + " does not exist");
            if (parent[std::size_t(root)] != -1 || seen[std::size_t(root)])
                throwParseError(name, "scene root node " + std::to_string(root) + " is not a distinct root");
            seen[std::size_t(root)] = true;
            roots.push_back(root);
        }
    } else {
        for (std::size_t i = 0; i < nodeCount; ++i)
            if (parent[i] == -1) roots.push_back(int(i));
        if (!roots.empty())
            notes.push_back("no scene: all " + std::to_string(roots.size()) + " root nodes used");
    }

    // Iterative so that a deep hierarchy cannot overflow the stack; nodes below a child
    // cycle are unreachable from a root because every node has at most one parent.
    std::vector<Instance> instances;
    std::vector<std::pair<int, Mat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, kIdentity});
    while (!stack.empty()) {
        auto [index, parentWorld] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = model.nodes[std::size_t(index)];
        const Mat4 world = multiply(parentWorld, localTransform(node, std::size_t(index), name));
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model.meshes.size())
                throwParseError(name, "node " + std::to_string(index) + ": mesh " +
                                          std::to_string(node.mesh) + " does not exist");
            instances.push_back({std::size_t(node.mesh), world});
        } else if (node.mesh < -1) {
            throwParseError(name, "node " + std::to_string(index) + ": negative mesh index");
        }
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
            stack.push_back({*it, world});
    }
    return instances;
}

// Required extensions that change how geometry is stored cannot be ignored: the buffers
// would be read as garbage. Extensions of materials, textures, lights etc. do not matter.
void checkExtensions(const tinygltf::Model& model, const std::string& name, std::vector<std::string>& notes) {
    static const char* const unsupportedGeometry[] = {"EXT_meshopt_compression", "KHR_meshopt_compression",
                                                      "KHR_mesh_quantization"};
    for (const std::string& ext : model.extensionsRequired)
        for (const char* bad : unsupportedGeometry)
            if (ext == bad) throwParseError(name, "requires the unsupported extension " + ext);
    for (const std::string& ext : model.extensionsUsed)
        if (ext == "EXT_mesh_gpu_instancing")
            notes.push_back("EXT_mesh_gpu_instancing ignored: one copy per node");
}

ImportedMesh importModel(const tinygltf::Model& model, const std::string& name, const std::string& format) {
    ImportedMesh result;
    result.format = format;
    checkExtensions(model, name, result.notes);
    std::vector<Instance> instances = sceneInstances(model, name, result.notes);

    std::map<std::pair<std::size_t, std::size_t>, PrimitiveGeometry> cache;
    std::uint64_t skipped = 0, dracoPrimitives = 0, leftover = 0, outputBytes = 0;
    bool morphTargets = false;
    TriangleMesh& out = result.mesh;
    for (const Instance& inst : instances) {
        const bool mirrored = linearDeterminant(inst.world) < 0;
        const std::size_t primitiveCount = model.meshes[inst.mesh].primitives.size();
        for (std::size_t p = 0; p < primitiveCount; ++p) {
            auto key = std::make_pair(inst.mesh, p);
            auto it = cache.find(key);
            if (it == cache.end()) it = cache.emplace(key, readPrimitive(model, inst.mesh, p, name)).first;
            const PrimitiveGeometry& g = it->second;
            if (g.skipped) {
                ++skipped;
                continue;
            }
            if (!model.meshes[inst.mesh].primitives[p].targets.empty()) morphTargets = true;
            dracoPrimitives += g.draco;
            leftover += g.leftoverIndices;

            const std::uint64_t base = out.positions.size();
            if (base + g.positions.size() >= kInvalidId)
                throwParseError(name, "the scene has more vertices than a mesh can hold");
            outputBytes += g.positions.size() * sizeof(Vec3) + g.triangles.size() * sizeof(Triangle);
            if (outputBytes > kMaxOutputBytes)
                throwParseError(name, "the instanced scene would exceed " + std::to_string(kMaxOutputBytes) +
                                          " bytes");

            for (const Vec3& pos : g.positions) out.positions.push_back(transformPoint(inst.world, pos));
            for (Triangle t : g.triangles) {
                if (mirrored) std::swap(t[1], t[2]);
                out.triangles.push_back(
                    {VertexId(t[0] + base), VertexId(t[1] + base), VertexId(t[2] + base)});
            }
            result.verticesRead += g.positions.size();
            result.facesRead += g.triangles.size();
        }
    }

    if (skipped) result.notes.push_back(std::to_string(skipped) + " points/lines primitives skipped");
    if (dracoPrimitives)
        result.notes.push_back(std::to_string(dracoPrimitives) +
                               " primitives decoded from KHR_draco_mesh_compression");
    if (leftover) result.notes.push_back(std::to_string(leftover) + " trailing TRIANGLES indices ignored");
    if (!model.skins.empty() || !model.animations.empty())
        result.notes.push_back("skinning and animation ignored (bind pose with node transforms)");
    if (morphTargets) result.notes.push_back("morph targets ignored");
    if (instances.empty()) result.notes.push_back("the scene contains no meshes");
    return result;
}

} // namespace

ImportedMesh readGltf(std::span<const std::uint8_t> bytes, const std::string& name,
                      const std::string& baseDir) {
    PreparedGltf prepared = prepareGltf(bytes, name);
    tinygltf::Model model = loadModel(prepared.bytes, false, name, baseDir);
    ImportedMesh result = importModel(model, name, "gltf");
    if (prepared.hadImages) result.notes.push_back("textures ignored");
    return result;
}

ImportedMesh readGlb(std::span<const std::uint8_t> bytes, const std::string& name,
                     const std::string& baseDir) {
    PreparedGltf prepared = prepareGlb(bytes, name);
    tinygltf::Model model = loadModel(prepared.bytes, true, name, baseDir);
    ImportedMesh result = importModel(model, name, "glb");
    if (prepared.hadImages) result.notes.push_back("textures ignored");
    if (prepared.ignoredTrailingBytes)
        result.notes.push_back(std::to_string(prepared.ignoredTrailingBytes) +
                               " bytes after the GLB length ignored");
    return result;
}

} // namespace mrmesh
