// Parametrization checks and ρ / ρ⁻¹ evaluation (Eck et al. §6: ρ⁻¹ is linear on each face
// of M', so ρ is found by locating a point among the param triangles of its base face).
#include "codec/encode/remesh/parametrization/ParametrizationQueries.h"

#include "mesh/Error.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mrmesh {

Parametrization trivialParametrization(const TriangleMesh& mesh) {
    Parametrization p;
    p.mesh = mesh;
    p.base.faces = mesh.triangles;
    p.base.vertexOnMesh.resize(mesh.vertexCount());
    for (VertexId v = 0; v < mesh.vertexCount(); ++v) p.base.vertexOnMesh[v] = v;
    p.baseFaceOfFace.resize(mesh.faceCount());
    p.cornerParams.reserve(3 * mesh.faceCount());
    for (FaceId f = 0; f < mesh.faceCount(); ++f) {
        p.baseFaceOfFace[f] = f;
        p.cornerParams.push_back({1, 0, 0});
        p.cornerParams.push_back({0, 1, 0});
        p.cornerParams.push_back({0, 0, 1});
    }
    return p;
}

namespace {

std::string describe(const BasePoint& x) {
    std::ostringstream s;
    s.precision(17);
    s << "base face " << x.baseFace << " (" << x.bary[0] << ", " << x.bary[1] << ", " << x.bary[2] << ")";
    return s.str();
}

} // namespace

std::string parametrizationProblem(const Parametrization& p, const ParametrizationCheckOptions& options) {
    const TriangleMesh& m = p.mesh;
    const std::size_t r = p.base.faces.size();
    if (p.baseFaceOfFace.size() != m.faceCount()) return "baseFaceOfFace has the wrong size";
    if (p.cornerParams.size() != 3 * m.faceCount()) return "cornerParams has the wrong size";
    if (r == 0) return "the base complex has no faces";
    for (VertexId v : p.base.vertexOnMesh)
        if (v >= m.vertexCount()) return "a base vertex sits on an invalid M' vertex";
    for (const Triangle& t : m.triangles)
        for (VertexId v : t)
            if (v >= m.vertexCount()) return "an M' face has an invalid vertex";
    BaseComplexAdjacency adjacency;
    try {
        adjacency = BaseComplexAdjacency(p.base);
    } catch (const Error& e) {
        return e.what();
    }

    std::vector<double> area(r, 0.0);
    for (FaceId f = 0; f < m.faceCount(); ++f) {
        std::uint32_t b = p.baseFaceOfFace[f];
        if (b >= r) return "M' face " + std::to_string(f) + " has an invalid base face";
        ParamTriangle t;
        for (int k = 0; k < 3; ++k) {
            const Barycentric& c = p.cornerParams[3 * f + k];
            double sum = c[0] + c[1] + c[2];
            if (!(std::abs(sum - 1) <= options.pointTolerance) ||
                !(std::min({c[0], c[1], c[2]}) >= -options.pointTolerance))
                return "corner " + std::to_string(k) + " of M' face " + std::to_string(f) +
                       " is not inside its base face";
            t[k] = paramPoint(c);
        }
        double a = 0.5 * orient(t[0], t[1], t[2]);
        if (!(a > 0)) return "M' face " + std::to_string(f) + " is not positively oriented in its base face";
        area[b] += a;
    }
    for (std::uint32_t b = 0; b < r; ++b)
        if (!(std::abs(area[b] - 0.5) <= 0.5 * options.areaTolerance)) {
            std::ostringstream s;
            s << "the M' faces of base face " << b << " cover " << area[b] / 0.5 << " of its area";
            return s.str();
        }

    // One canonical writing per M' vertex; every corner must agree with it.
    std::vector<BasePoint> where(m.vertexCount());
    for (FaceId f = 0; f < m.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) {
            VertexId v = m.triangles[f][k];
            BasePoint x = adjacency.canonical({p.baseFaceOfFace[f], p.cornerParams[3 * f + k]});
            if (where[v].baseFace == kInvalidId) {
                where[v] = x;
                continue;
            }
            const BasePoint& w = where[v];
            double d = 0;
            for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(w.bary[i] - x.bary[i]));
            if (w.baseFace != x.baseFace || !(d <= options.pointTolerance))
                return "M' vertex " + std::to_string(v) + " is at " + describe(w) + " and at " + describe(x);
        }
    std::vector<VertexId> vertexOfBase(p.base.vertexCount(), kInvalidId);
    for (VertexId v = 0; v < m.vertexCount(); ++v) {
        const BasePoint& w = where[v];
        if (w.baseFace == kInvalidId) continue;
        for (int k = 0; k < 3; ++k)
            if (w.bary[k] >= 1 - options.pointTolerance) {
                VertexId bv = p.base.faces[w.baseFace][k];
                if (p.base.vertexOnMesh[bv] != v)
                    return "M' vertex " + std::to_string(v) + " maps to base vertex " + std::to_string(bv) +
                           ", which sits on M' vertex " + std::to_string(p.base.vertexOnMesh[bv]);
                vertexOfBase[bv] = v;
            }
    }
    for (VertexId bv = 0; bv < p.base.vertexCount(); ++bv)
        if (vertexOfBase[bv] == kInvalidId)
            return "base vertex " + std::to_string(bv) + " is not the image of its M' vertex " +
                   std::to_string(p.base.vertexOnMesh[bv]);
    return {};
}

void validateParametrization(const Parametrization& p, const ParametrizationCheckOptions& options) {
    std::string problem = parametrizationProblem(p, options);
    if (!problem.empty()) throwMeshError("invalid parametrization: " + problem);
}

ParametrizationQueries::ParametrizationQueries(const Parametrization& p)
    : p_(&p), adjacency_(p.base), facesOfBase_(p.base.faces.size()), grids_(p.base.faces.size()),
      density_(p.mesh.faceCount(), 0.0) {
    for (FaceId f = 0; f < p.mesh.faceCount(); ++f) facesOfBase_[p.baseFaceOfFace[f]].push_back(f);
    for (std::uint32_t b = 0; b < facesOfBase_.size(); ++b) {
        std::vector<ParamTriangle> tris;
        tris.reserve(facesOfBase_[b].size());
        for (FaceId f : facesOfBase_[b]) tris.push_back(paramTriangle(f));
        grids_[b] = ParamTriangleGrid(std::move(tris));
    }
    for (FaceId f = 0; f < p.mesh.faceCount(); ++f) {
        const Triangle& t = p.mesh.triangles[f];
        const std::vector<Vec3>& x = p.mesh.positions;
        double area3 = 0.5 * norm(cross(x[t[1]] - x[t[0]], x[t[2]] - x[t[0]]));
        ParamTriangle q = paramTriangle(f);
        double area2 = 0.5 * orient(q[0], q[1], q[2]);
        density_[f] = area2 > 0 ? area3 / area2 : 0.0;
    }
}

ParamTriangle ParametrizationQueries::paramTriangle(FaceId f) const {
    return {paramPoint(p_->cornerParams[3 * f]), paramPoint(p_->cornerParams[3 * f + 1]),
            paramPoint(p_->cornerParams[3 * f + 2])};
}

MeshPoint ParametrizationQueries::locate(const BasePoint& x) const {
    return locateInFace(adjacency_.canonical(x));
}

MeshPoint ParametrizationQueries::locateInFace(const BasePoint& x) const {
    GridLocation g = grids_[x.baseFace].locate(paramPoint(x.bary));
    if (g.triangle == kInvalidId)
        throwMeshError("base face " + std::to_string(x.baseFace) + " has no M' faces");
    return {facesOfBase_[x.baseFace][g.triangle], g.bary};
}

Vec3 ParametrizationQueries::position(const MeshPoint& y) const {
    const Triangle& t = p_->mesh.triangles[y.face];
    const std::vector<Vec3>& x = p_->mesh.positions;
    return y.bary[0] * x[t[0]] + y.bary[1] * x[t[1]] + y.bary[2] * x[t[2]];
}

BasePoint ParametrizationQueries::inverse(const MeshPoint& y) const {
    BasePoint out{p_->baseFaceOfFace[y.face], {0, 0, 0}};
    for (int k = 0; k < 3; ++k) {
        const Barycentric& c = p_->cornerParams[3 * y.face + k];
        for (int i = 0; i < 3; ++i) out.bary[i] += y.bary[k] * c[i];
    }
    return out;
}

} // namespace mrmesh
