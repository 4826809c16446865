// The glTF writer builds a tinygltf::Model and serializes it with TinyGLTF::
// WriteGltfSceneToStream rather than assembling JSON by hand with nlohmann::json: tinygltf is
// the library the reader already uses, so the writer shares its object model, and it owns the
// fiddly parts of the container — GLB chunk headers and 4-byte padding, base64 data: URIs,
// which properties are omitted when unset (an accessor without bufferView, as Draco needs).
#include "convert/GltfWriter.h"
#include "convert/DracoEncode.h"
#include "convert/DracoMesh.h"
#include "convert/TinyGltf.h"
#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

namespace mrmesh {

namespace {

using tinygltf::Value;

// Largest vertex count whose indices fit UNSIGNED_SHORT: 65535 is the primitive-restart
// value, which glTF forbids in indices.
constexpr std::size_t kMaxShortVertices = 65535;

class ModelBuilder {
  public:
    explicit ModelBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

    // Appends bytes to the one buffer, 4-byte aligned (float accessors need it), and returns
    // a new bufferView over them.
    int addView(const void* data, std::size_t bytes, int target) {
        std::vector<unsigned char>& buffer = model_.buffers[0].data;
        buffer.resize((buffer.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buffer.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model_.bufferViews.push_back(view);
        return int(model_.bufferViews.size() - 1);
    }

    int addAccessor(int view, int componentType, std::size_t count, int type, std::vector<double> min = {},
                    std::vector<double> max = {}) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        model_.accessors.push_back(a);
        return int(model_.accessors.size() - 1);
    }

  private:
    tinygltf::Model& model_;
};

void boxOf(const std::vector<float>& xyz, std::vector<double>& min, std::vector<double>& max) {
    min.assign(3, std::numeric_limits<double>::infinity());
    max.assign(3, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            min[k] = std::min(min[k], double(xyz[i + k]));
            max[k] = std::max(max[k], double(xyz[i + k]));
        }
}

Value levelExtras(const GltfLevel& level) {
    Value::Object mrmesh;
    mrmesh["error_bound"] = Value(level.errorBound);
    mrmesh["faces"] = Value(int(level.indices.size() / 3));
    if (level.dracoBits > 0) {
        mrmesh["draco_bits"] = Value(level.dracoBits);
        mrmesh["draco_error"] = Value(level.dracoError);
    }
    Value::Object extras;
    extras["mrmesh"] = Value(mrmesh);
    return Value(extras);
}

// One TRIANGLES primitive with its accessors (and, plain, their bufferViews).
tinygltf::Primitive addPrimitive(ModelBuilder& builder, const GltfLevel& level,
                                 const std::vector<float>& normals) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t vertexCount = level.positions.size() / 3;
    if (level.dracoBits <= 0) {
        std::vector<double> min, max;
        boxOf(level.positions, min, max);
        const int pv = builder.addView(level.positions.data(), level.positions.size() * sizeof(float),
                                       TINYGLTF_TARGET_ARRAY_BUFFER);
        prim.attributes["POSITION"] =
            builder.addAccessor(pv, TINYGLTF_COMPONENT_TYPE_FLOAT, vertexCount, TINYGLTF_TYPE_VEC3, min, max);
        const int nv =
            builder.addView(normals.data(), normals.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
        prim.attributes["NORMAL"] =
            builder.addAccessor(nv, TINYGLTF_COMPONENT_TYPE_FLOAT, vertexCount, TINYGLTF_TYPE_VEC3);
        if (!level.texcoords.empty()) {
            const int tv = builder.addView(level.texcoords.data(), level.texcoords.size() * sizeof(float),
                                           TINYGLTF_TARGET_ARRAY_BUFFER);
            prim.attributes["TEXCOORD_0"] =
                builder.addAccessor(tv, TINYGLTF_COMPONENT_TYPE_FLOAT, vertexCount, TINYGLTF_TYPE_VEC2);
        }
        int iv;
        int componentType;
        if (vertexCount <= kMaxShortVertices) {
            std::vector<std::uint16_t> shorts(level.indices.begin(), level.indices.end());
            iv = builder.addView(shorts.data(), shorts.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        } else {
            iv = builder.addView(level.indices.data(), level.indices.size() * 4,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        }
        prim.indices = builder.addAccessor(iv, componentType, level.indices.size(), TINYGLTF_TYPE_SCALAR);
        return prim;
    }

    DracoEncoded encoded =
        encodeDraco(level.positions, normals, level.indices, level.dracoBits, level.texcoords);
    // The accessors must describe what the Draco decoder will produce: its point count and
    // the min/max of its dequantized positions, so decode what was encoded.
    TriangleMesh decoded = decodeDracoMesh(encoded.bytes, "Draco primitive", encoded.positionId);
    std::vector<float> decodedXyz;
    decodedXyz.reserve(3 * decoded.positions.size());
    for (const Vec3& p : decoded.positions)
        for (int k = 0; k < 3; ++k) decodedXyz.push_back(float(p[k]));
    std::vector<double> min, max;
    boxOf(decodedXyz, min, max);
    const std::size_t points = decoded.positions.size();
    // No target: this bufferView holds a Draco bitstream, not vertex or index data.
    const int dracoView = builder.addView(encoded.bytes.data(), encoded.bytes.size(), 0);
    prim.attributes["POSITION"] =
        builder.addAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, points, TINYGLTF_TYPE_VEC3, min, max);
    prim.attributes["NORMAL"] =
        builder.addAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, points, TINYGLTF_TYPE_VEC3);
    if (encoded.texcoordId >= 0)
        prim.attributes["TEXCOORD_0"] =
            builder.addAccessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, points, TINYGLTF_TYPE_VEC2);
    prim.indices = builder.addAccessor(-1,
                                       points <= kMaxShortVertices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                                                   : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                       3 * decoded.triangles.size(), TINYGLTF_TYPE_SCALAR);
    Value::Object attributes;
    attributes["POSITION"] = Value(encoded.positionId);
    attributes["NORMAL"] = Value(encoded.normalId);
    if (encoded.texcoordId >= 0) attributes["TEXCOORD_0"] = Value(encoded.texcoordId);
    Value::Object draco;
    draco["bufferView"] = Value(dracoView);
    draco["attributes"] = Value(attributes);
    prim.extensions["KHR_draco_mesh_compression"] = Value(draco);
    return prim;
}

} // namespace

std::vector<float> vertexNormals(const std::vector<float>& positions,
                                 const std::vector<std::uint32_t>& indices) {
    const std::size_t n = positions.size() / 3;
    std::vector<double> sum(3 * n, 0.0);
    auto at = [&](std::uint32_t v) {
        return Vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    };
    for (std::size_t f = 0; f + 2 < indices.size(); f += 3) {
        const Vec3 a = at(indices[f]), b = at(indices[f + 1]), c = at(indices[f + 2]);
        const Vec3 e1 = b - a, e2 = c - a;
        // The cross product's length is twice the area: area weighting comes for free.
        const Vec3 cr(e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x);
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) sum[3 * indices[f + k] + j] += cr[j];
    }
    std::vector<float> out(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
        const double len = std::sqrt(sum[3 * v] * sum[3 * v] + sum[3 * v + 1] * sum[3 * v + 1] +
                                     sum[3 * v + 2] * sum[3 * v + 2]);
        for (int j = 0; j < 3; ++j)
            out[3 * v + j] = len > 0 ? float(sum[3 * v + j] / len) : (j == 2 ? 1.f : 0.f);
    }
    return out;
}

GltfLevel gltfLevelFromMesh(const TriangleMesh& mesh) {
    GltfLevel level;
    level.positions.reserve(3 * mesh.positions.size());
    for (const Vec3& p : mesh.positions)
        for (int k = 0; k < 3; ++k) level.positions.push_back(float(p[k]));
    level.indices.reserve(3 * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) level.indices.insert(level.indices.end(), t.begin(), t.end());
    level.normals = vertexNormals(level.positions, level.indices);
    return level;
}

std::vector<double> lodScreenCoverage(const std::vector<double>& errorBounds, double diagonal) {
    std::vector<double> coverage(errorBounds.size(), 0.0);
    for (std::size_t i = 0; i + 1 < errorBounds.size(); ++i) {
        const double next = errorBounds[i + 1];
        const double h = next > 0 ? diagonal / (kScreenPixels * next) : 1.0;
        coverage[i] = std::min(1.0, h * h);
    }
    return coverage;
}

std::vector<std::uint8_t> encodeGltf(const GltfDocument& document) {
    if (document.levels.empty()) throwMeshError("glTF export needs at least one mesh");
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "mrmesh";
    ModelBuilder builder(model);
    bool draco = false;
    const bool chain = document.levels.size() > 1;
    for (std::size_t i = 0; i < document.levels.size(); ++i) {
        const GltfLevel& level = document.levels[i];
        if (level.indices.empty() || level.positions.empty())
            throwMeshError("glTF cannot hold an empty mesh (level " + std::to_string(i) +
                           " has no triangles)");
        const std::vector<float> normals =
            level.normals.empty() ? vertexNormals(level.positions, level.indices) : level.normals;
        tinygltf::Mesh mesh;
        mesh.name = chain ? document.nodeName + "_LOD" + std::to_string(i) : document.nodeName;
        mesh.primitives.push_back(addPrimitive(builder, level, normals));
        draco |= level.dracoBits > 0;
        tinygltf::Node node;
        node.name = mesh.name;
        node.mesh = int(i);
        if (level.errorBound >= 0) {
            mesh.extras = levelExtras(level);
            node.extras = levelExtras(level);
        }
        model.meshes.push_back(std::move(mesh));
        model.nodes.push_back(std::move(node));
    }
    // Node 0 keeps the plain input name: it is the model; the chain's other nodes are LODs.
    model.nodes[0].name = document.nodeName;
    if (chain) {
        Value::Array ids;
        for (std::size_t i = 1; i < document.levels.size(); ++i) ids.push_back(Value(int(i)));
        Value::Object lod;
        lod["ids"] = Value(ids);
        model.nodes[0].extensions["MSFT_lod"] = Value(lod);
        Value::Object extras =
            model.nodes[0].extras.IsObject() ? model.nodes[0].extras.Get<Value::Object>() : Value::Object{};
        Value::Array coverage;
        for (double c : document.screenCoverage) coverage.push_back(Value(c));
        extras["MSFT_screencoverage"] = Value(coverage);
        model.nodes[0].extras = Value(extras);
        model.extensionsUsed.push_back("MSFT_lod");
    }
    if (draco) {
        model.extensionsUsed.push_back("KHR_draco_mesh_compression");
        model.extensionsRequired.push_back("KHR_draco_mesh_compression");
    }
    tinygltf::Scene scene;
    scene.name = document.nodeName;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, !document.binary, document.binary))
        throwMeshError("tinygltf failed to serialize the glTF document");
    const std::string s = stream.str();
    return {s.begin(), s.end()};
}

} // namespace mrmesh
