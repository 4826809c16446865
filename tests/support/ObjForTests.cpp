#include "support/ObjForTests.h"

#include <stdexcept>
#include <tiny_obj_loader.h>

namespace mrmesh::test {

TriangleMesh readObjForTests(const std::string& path) {
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    if (!reader.ParseFromFile(path, config)) throw std::runtime_error(path + ": " + reader.Error());
    TriangleMesh m;
    const auto& v = reader.GetAttrib().vertices;
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) m.positions.push_back({v[i], v[i + 1], v[i + 2]});
    for (const auto& shape : reader.GetShapes())
        for (std::size_t i = 0; i + 2 < shape.mesh.indices.size(); i += 3)
            m.triangles.push_back({VertexId(shape.mesh.indices[i].vertex_index),
                                   VertexId(shape.mesh.indices[i + 1].vertex_index),
                                   VertexId(shape.mesh.indices[i + 2].vertex_index)});
    return m;
}

} // namespace mrmesh::test
