// Stanford PLY importer: ascii, binary_little_endian and binary_big_endian; faces from a
// "face" element of polygons and from a "tristrips" element of triangle strips (Stanford's
// and Cyberware's tools wrote their scans that way), or both.
//
// Hand-written rather than CGAL's reader: CGAL allocates from header counts without checking
// them against the file size, reports no byte offset or line, and fixes which list count and
// index types it accepts. Here every element count is checked against the bytes left before
// anything is allocated, any scalar or list type is read or skipped in any element, and errors
// name the byte (binary) or line (ascii).
#include "convert/ByteReader.h"
#include "convert/FanTriangulation.h"
#include "convert/MeshIO.h"
#include "convert/TextScanner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace mrmesh {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> plyTypeFromName(std::string_view s) {
    if (s == "char" || s == "int8") return PlyType::Int8;
    if (s == "uchar" || s == "uint8") return PlyType::UInt8;
    if (s == "short" || s == "int16") return PlyType::Int16;
    if (s == "ushort" || s == "uint16") return PlyType::UInt16;
    if (s == "int" || s == "int32") return PlyType::Int32;
    if (s == "uint" || s == "uint32") return PlyType::UInt32;
    if (s == "float" || s == "float32") return PlyType::Float32;
    if (s == "double" || s == "float64") return PlyType::Float64;
    return std::nullopt;
}

std::size_t plyTypeSize(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
        return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
        return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

bool plyTypeIsInteger(PlyType t) {
    return t != PlyType::Float32 && t != PlyType::Float64;
}

double loadDouble(PlyType t, const std::uint8_t* p, bool be) {
    switch (t) {
    case PlyType::Int8:
        return ByteReader::load<std::int8_t>(p, be);
    case PlyType::UInt8:
        return ByteReader::load<std::uint8_t>(p, be);
    case PlyType::Int16:
        return ByteReader::load<std::int16_t>(p, be);
    case PlyType::UInt16:
        return ByteReader::load<std::uint16_t>(p, be);
    case PlyType::Int32:
        return ByteReader::load<std::int32_t>(p, be);
    case PlyType::UInt32:
        return ByteReader::load<std::uint32_t>(p, be);
    case PlyType::Float32:
        return ByteReader::load<float>(p, be);
    case PlyType::Float64:
        return ByteReader::load<double>(p, be);
    }
    return 0;
}

// Integer types only (the header parser refuses float counts and indices); every PLY
// integer type is exact in a double, so the scalar loader serves.
std::int64_t loadInt(PlyType t, const std::uint8_t* p, bool be) {
    return std::int64_t(loadDouble(t, p, be));
}

// What the reader does with a property. Red, Green, Blue: of a face or edge; Vertex1, Vertex2:
// of an edge; StripIndices: of the tristrips element.
enum class Role { Skip, X, Y, Z, FaceIndices, Red, Green, Blue, Vertex1, Vertex2, StripIndices };
constexpr std::size_t kRoleCount = 11;

bool isCoordinate(Role r) {
    return r == Role::X || r == Role::Y || r == Role::Z;
}

struct PlyProperty {
    std::string name;
    bool isList = false;
    PlyType countType = PlyType::UInt8; // lists only
    PlyType valueType = PlyType::Float32;
    Role role = Role::Skip;
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t headerLine = 0;
    std::vector<PlyProperty> properties;

    // The fewest bytes one record can take: a list may be empty but its count is always there.
    std::uint64_t minBinaryRecordBytes() const {
        std::uint64_t n = 0;
        for (const PlyProperty& p : properties) n += plyTypeSize(p.isList ? p.countType : p.valueType);
        return n;
    }
    // In ascii every property is at least one digit and one separator.
    std::uint64_t minAsciiRecordBytes() const { return 2 * std::uint64_t(properties.size()); }
    bool allScalar() const {
        for (const PlyProperty& p : properties)
            if (p.isList) return false;
        return true;
    }
};

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::Ascii;
    std::vector<PlyElement> elements;
    std::size_t dataOffset = 0;
    std::uint64_t dataLine = 0; // line of the first data record (ascii)
    int vertexElement = -1, faceElement = -1, stripElement = -1;
    int edgeElement = -1; // the first element named "edge"
    std::vector<std::string> warnings;

    bool hasRoles(int element, std::initializer_list<Role> roles) const {
        if (element < 0) return false;
        for (Role r : roles) {
            bool found = false;
            for (const PlyProperty& p : elements[std::size_t(element)].properties)
                found = found || p.role == r;
            if (!found) return false;
        }
        return true;
    }
    bool faceColors() const { return hasRoles(faceElement, {Role::Red, Role::Green, Role::Blue}); }
    bool edges() const { return hasRoles(edgeElement, {Role::Vertex1, Role::Vertex2}); }
    bool edgeColors() const { return edges() && hasRoles(edgeElement, {Role::Red, Role::Green, Role::Blue}); }
};

std::vector<std::string_view> splitLine(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

// Skipped header lines are reported one by one up to this many, then only counted: a binary
// file whose end_header is missing would otherwise give one warning per "line" of its data.
constexpr std::size_t kMaxHeaderWarnings = 8;

PlyHeader parseHeader(std::span<const std::uint8_t> bytes, const std::string& name) {
    TextScanner in(bytes, name);
    PlyHeader h;
    if (in.restOfLine() != "ply") in.fail("not a PLY file (first line must be 'ply')");
    bool haveFormat = false;
    std::uint64_t skippedLines = 0;
    for (;;) {
        if (in.atEnd()) in.fail("header has no end_header line");
        std::uint64_t lineNo = in.line();
        std::string_view line = in.restOfLine();
        std::vector<std::string_view> w = splitLine(line);
        auto fail = [&](const std::string& what) { throwParseErrorAtLine(name, lineNo, what); };
        if (w.empty()) continue;
        if (w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") break;
        if (w[0] == "format") {
            if (w.size() < 2) fail("format line needs an encoding");
            if (w[1] == "ascii")
                h.encoding = PlyEncoding::Ascii;
            else if (w[1] == "binary_little_endian")
                h.encoding = PlyEncoding::BinaryLittleEndian;
            else if (w[1] == "binary_big_endian")
                h.encoding = PlyEncoding::BinaryBigEndian;
            else
                fail("unknown PLY format '" + TextScanner::show(w[1]) + "'");
            haveFormat = true;
        } else if (w[0] == "element") {
            if (w.size() != 3) fail("element line must be 'element NAME COUNT'");
            PlyElement e;
            e.name = std::string(w[1]);
            e.count = TextScanner(bytes, name, 0, 0, lineNo).parseCount(w[2], "element count");
            e.headerLine = lineNo;
            if (e.name == "vertex" || e.name == "face" || e.name == "tristrips") {
                int& slot = e.name == "vertex" ? h.vertexElement
                                               : (e.name == "face" ? h.faceElement : h.stripElement);
                if (slot >= 0) fail("duplicate element '" + e.name + "'");
                slot = int(h.elements.size());
            }
            if (e.name == "edge" && h.edgeElement < 0) h.edgeElement = int(h.elements.size());
            h.elements.push_back(std::move(e));
        } else if (w[0] == "property") {
            if (h.elements.empty()) fail("property before any element");
            PlyElement& e = h.elements.back();
            PlyProperty p;
            if (w.size() >= 2 && w[1] == "list") {
                if (w.size() != 5) fail("list property must be 'property list COUNTTYPE VALUETYPE NAME'");
                auto ct = plyTypeFromName(w[2]), vt = plyTypeFromName(w[3]);
                if (!ct || !vt) fail("unknown property type in list property");
                if (!plyTypeIsInteger(*ct)) fail("list count type must be an integer type");
                p.isList = true;
                p.countType = *ct;
                p.valueType = *vt;
                p.name = std::string(w[4]);
            } else {
                if (w.size() != 3) fail("property must be 'property TYPE NAME'");
                auto vt = plyTypeFromName(w[1]);
                if (!vt) fail("unknown property type '" + TextScanner::show(w[1]) + "'");
                p.valueType = *vt;
                p.name = std::string(w[2]);
            }
            if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z")) {
                if (p.isList) fail("vertex property " + p.name + " must be a scalar");
                p.role = p.name == "x" ? Role::X : (p.name == "y" ? Role::Y : Role::Z);
            }
            const bool isStrips = e.name == "tristrips";
            if ((e.name == "face" || isStrips) && p.isList &&
                (p.name == "vertex_indices" || p.name == "vertex_index")) {
                const Role indices = isStrips ? Role::StripIndices : Role::FaceIndices;
                bool haveOne = false;
                for (const PlyProperty& q : e.properties) haveOne = haveOne || q.role == indices;
                if (!haveOne) {
                    if (!plyTypeIsInteger(p.valueType)) fail(e.name + " index type must be an integer type");
                    p.role = indices;
                }
            }
            for (const PlyProperty& q : e.properties)
                if (isCoordinate(p.role) && q.role == p.role) fail("duplicate vertex property " + p.name);
            // Colours and edge ends, read for viewing only: the first scalar of each name counts.
            const bool isEdge = e.name == "edge" && int(h.elements.size()) - 1 == h.edgeElement;
            if (!p.isList && (e.name == "face" || isEdge)) {
                Role r = p.name == "red" ? Role::Red
                                         : (p.name == "green" ? Role::Green
                                                              : (p.name == "blue" ? Role::Blue : Role::Skip));
                if (isEdge && p.name == "vertex1") r = Role::Vertex1;
                if (isEdge && p.name == "vertex2") r = Role::Vertex2;
                for (const PlyProperty& q : e.properties)
                    if (q.role == r) r = Role::Skip;
                p.role = r;
            }
            e.properties.push_back(std::move(p));
        } else {
            // Not a keyword: Blender 2.4 wrote "Created by Blender ..." without "comment". The
            // lines that matter (format, element, property, end_header) are still checked.
            if (++skippedLines <= kMaxHeaderWarnings)
                h.warnings.push_back(messageAtLine(name, lineNo,
                                                   "header line '" + TextScanner::show(line) +
                                                       "' is not a PLY keyword; skipped"));
        }
    }
    if (!haveFormat) in.fail("header has no format line");
    if (skippedLines > kMaxHeaderWarnings)
        h.warnings.push_back(escapeForMessage(name + ": " +
                                              std::to_string(skippedLines - kMaxHeaderWarnings) +
                                              " more header lines that are not PLY keywords skipped"));
    h.dataOffset = in.offset();
    h.dataLine = in.line();
    return h;
}

// A strip index that ends the current run. Writers stored -1; in an unsigned binary index type
// that becomes the type's largest value (as OpenGL's fixed primitive restart index), and an
// ascii file may write either.
bool isStripRestart(std::int64_t index, PlyType type) {
    switch (type) {
    case PlyType::UInt8:
        return index == -1 || index == 0xff;
    case PlyType::UInt16:
        return index == -1 || index == 0xffff;
    case PlyType::UInt32:
        return index == -1 || index == 0xffffffff;
    default:
        return index == -1;
    }
}

struct ReadState {
    ReadState(ImportedMesh& out_, const PlyHeader& header_) : out(out_), header(header_) {}

    ImportedMesh& out;
    const PlyHeader& header;
    std::vector<VertexId> corners;
    std::vector<VertexId> strip; // the strip being read, kInvalidId at each restart
    std::uint64_t degenerateFaces = 0, faceTriangles = 0;
    std::uint64_t strips = 0, stripTriangles = 0, shortRuns = 0;
    std::uint64_t droppedEdges = 0;
    std::array<double, kRoleCount> record{}; // the values of the record being read, by role
    // Strip triangles have no face colour, and the viewer's colours must be one per triangle.
    const bool faceColors = header.faceColors() && header.stripElement < 0;
    const bool edges = header.edges(), edgeColors = header.edgeColors();

    void appendFace() {
        if (corners.size() < 3) {
            ++degenerateFaces;
            return;
        }
        const std::size_t before = out.mesh.triangles.size();
        appendFan(out.mesh.triangles, corners);
        faceTriangles += out.mesh.triangles.size() - before;
    }

    // Triangle k of a run is (v_k, v_k+1, v_k+2), the first two swapped for odd k: the strip
    // turns the other way at every step, so this keeps every triangle wound like the first.
    // A run of 3 vertices or more gives its triangles; shorter runs are counted, empty ones
    // (restarts in a row, at the start or the end) are not.
    void appendStrip() {
        std::size_t runStart = 0;
        for (std::size_t i = 0; i <= strip.size(); ++i) {
            if (i < strip.size() && strip[i] != kInvalidId) continue;
            const std::size_t runLength = i - runStart;
            if (runLength > 0 && runLength < 3) ++shortRuns;
            if (runLength >= 3) ++strips;
            for (std::size_t k = 0; k + 2 < runLength; ++k) {
                const VertexId* v = strip.data() + runStart + k;
                if (k % 2 == 0)
                    out.mesh.triangles.push_back({v[0], v[1], v[2]});
                else
                    out.mesh.triangles.push_back({v[1], v[0], v[2]});
                ++stripTriangles;
            }
            runStart = i + 1;
        }
    }

    void startRecord() { record.fill(0); }
    // After each face or edge record: its colour and segment, for the viewer.
    void finishRecord(bool isFace, bool isEdge, const PlyProperty* colorType) {
        if (isFace && faceColors) out.faceColors.resize(out.mesh.triangles.size(), color(colorType));
        if (!isEdge || !edges) return;
        const double a = record[std::size_t(Role::Vertex1)], b = record[std::size_t(Role::Vertex2)];
        const double n = double(out.mesh.positions.size());
        if (!(a >= 0 && a < n && b >= 0 && b < n) || a != std::floor(a) || b != std::floor(b)) {
            ++droppedEdges;
            return;
        }
        out.edges.push_back({VertexId(a), VertexId(b)});
        if (edgeColors) out.edgeColors.push_back(color(colorType));
    }
    // Integer channels are bytes (clamped); float channels are 0..1.
    std::array<std::uint8_t, 3> color(const PlyProperty* type) const {
        std::array<std::uint8_t, 3> c{};
        const bool unit = type && !plyTypeIsInteger(type->valueType);
        for (int k = 0; k < 3; ++k) {
            double v = record[std::size_t(Role::Red) + std::size_t(k)] * (unit ? 255.0 : 1.0);
            c[std::size_t(k)] = std::uint8_t(std::lround(std::isfinite(v) ? std::clamp(v, 0.0, 255.0) : 0.0));
        }
        return c;
    }
};

const PlyProperty* redProperty(const PlyElement& e) {
    for (const PlyProperty& p : e.properties)
        if (p.role == Role::Red) return &p;
    return nullptr;
}

void checkCountsFitFile(const PlyHeader& h, std::uint64_t available, const std::string& name) {
    bool ascii = h.encoding == PlyEncoding::Ascii;
    std::uint64_t needed = 0;
    for (const PlyElement& e : h.elements) {
        std::uint64_t perRecord = ascii ? e.minAsciiRecordBytes() : e.minBinaryRecordBytes();
        std::uint64_t bytes = 0;
        if (__builtin_mul_overflow(e.count, perRecord, &bytes) ||
            __builtin_add_overflow(needed, bytes, &needed) || needed > available + (ascii ? 1 : 0))
            throwParseErrorAtLine(name, e.headerLine,
                                  "element '" + TextScanner::show(e.name) + "' count " +
                                      std::to_string(e.count) + " needs more bytes than the file holds (" +
                                      std::to_string(available) + " bytes of data)");
    }
}

VertexId checkedIndex(std::int64_t index, std::uint64_t vertexCount, const char* what, auto fail) {
    if (index < 0 || std::uint64_t(index) >= vertexCount)
        fail(std::string(what) + " " + std::to_string(index) + " out of range (" +
             std::to_string(vertexCount) + " vertices)");
    return VertexId(index);
}

// A strip value as read: kInvalidId for a restart, otherwise a checked index.
VertexId checkedStripIndex(std::int64_t index, PlyType type, std::uint64_t vertexCount, auto fail) {
    return isStripRestart(index, type) ? kInvalidId : checkedIndex(index, vertexCount, "strip index", fail);
}

void readBinary(std::span<const std::uint8_t> bytes, const std::string& name, ReadState& s) {
    const PlyHeader& h = s.header;
    bool be = h.encoding == PlyEncoding::BinaryBigEndian;
    ByteReader in(bytes, name, h.dataOffset);
    std::vector<Vec3>& positions = s.out.mesh.positions;
    const std::uint64_t vertexCount = positions.size();
    for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
        const PlyElement& e = h.elements[ei];
        bool isVertex = int(ei) == h.vertexElement, isFace = int(ei) == h.faceElement;
        bool isEdge = int(ei) == h.edgeElement && h.edges(), isStrip = int(ei) == h.stripElement;
        const PlyProperty* colorType = redProperty(e);
        if (!isVertex && !isFace && !isEdge && !isStrip && e.allScalar()) {
            // The count was checked against the file size, so this product cannot overflow.
            in.skip(e.count * e.minBinaryRecordBytes(), ("element " + TextScanner::show(e.name)).c_str());
            continue;
        }
        if (e.properties.empty()) continue;
        for (std::uint64_t r = 0; r < e.count; ++r) {
            s.startRecord();
            for (const PlyProperty& p : e.properties) {
                if (!p.isList) {
                    std::size_t size = plyTypeSize(p.valueType);
                    in.require(size, "record");
                    if (p.role != Role::Skip) {
                        double v = loadDouble(p.valueType, bytes.data() + in.offset(), be);
                        if (isCoordinate(p.role))
                            positions[r][p.role == Role::X ? 0 : (p.role == Role::Y ? 1 : 2)] = v;
                        else
                            s.record[std::size_t(p.role)] = v;
                    }
                    in.skip(size, "record");
                    continue;
                }
                std::size_t listStart = in.offset();
                in.require(plyTypeSize(p.countType), "list count");
                std::int64_t n = loadInt(p.countType, bytes.data() + in.offset(), be);
                if (n < 0)
                    in.fail("negative list count " + std::to_string(n) + " in element '" +
                            TextScanner::show(e.name) + "'");
                in.skip(plyTypeSize(p.countType), "list count");
                std::uint64_t valueSize = plyTypeSize(p.valueType);
                if (std::uint64_t(n) > in.remaining() / valueSize)
                    in.failAt(listStart,
                              "list of " + std::to_string(n) + " values runs past the end of the file");
                if (p.role == Role::StripIndices) {
                    s.strip.clear();
                    for (std::int64_t k = 0; k < n; ++k) {
                        std::int64_t idx = loadInt(p.valueType, bytes.data() + in.offset(), be);
                        s.strip.push_back(
                            checkedStripIndex(idx, p.valueType, vertexCount, [&](const std::string& what) {
                                in.fail(what + " in strip " + std::to_string(r));
                            }));
                        in.skip(valueSize, "strip index");
                    }
                    s.appendStrip();
                    continue;
                }
                if (p.role != Role::FaceIndices) {
                    in.skip(std::uint64_t(n) * valueSize, "list");
                    continue;
                }
                s.corners.clear();
                for (std::int64_t k = 0; k < n; ++k) {
                    std::int64_t idx = loadInt(p.valueType, bytes.data() + in.offset(), be);
                    s.corners.push_back(
                        checkedIndex(idx, vertexCount, "face index", [&](const std::string& what) {
                            in.fail(what + " in face " + std::to_string(r));
                        }));
                    in.skip(valueSize, "face index");
                }
                s.appendFace();
            }
            s.finishRecord(isFace, isEdge, colorType);
        }
    }
    if (!in.atEnd())
        s.out.notes.push_back(std::to_string(in.remaining()) + " trailing bytes after the data ignored");
}

void readAscii(std::span<const std::uint8_t> bytes, const std::string& name, ReadState& s) {
    const PlyHeader& h = s.header;
    TextScanner in(bytes, name, 0, h.dataOffset, h.dataLine);
    auto fail = [&](const std::string& what) { in.fail(what); };
    auto token = [&](const char* what) { return in.requireToken(what); };
    std::vector<Vec3>& positions = s.out.mesh.positions;
    const std::uint64_t vertexCount = positions.size();
    for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
        const PlyElement& e = h.elements[ei];
        if (e.properties.empty()) continue;
        const bool isFace = int(ei) == h.faceElement, isEdge = int(ei) == h.edgeElement && h.edges();
        const PlyProperty* colorType = redProperty(e);
        for (std::uint64_t r = 0; r < e.count; ++r) {
            s.startRecord();
            for (const PlyProperty& p : e.properties) {
                if (!p.isList) {
                    double v = in.parseDouble(token("property value"), "property value");
                    if (isCoordinate(p.role))
                        positions[r][p.role == Role::X ? 0 : (p.role == Role::Y ? 1 : 2)] = v;
                    else if (p.role != Role::Skip)
                        s.record[std::size_t(p.role)] = v;
                    continue;
                }
                std::int64_t n = in.parseInt(token("list count"), "list count");
                if (n < 0)
                    fail("negative list count " + std::to_string(n) + " in element '" +
                         TextScanner::show(e.name) + "'");
                // Each value takes at least two characters, so a larger count cannot be real.
                if (std::uint64_t(n) > in.remaining() / 2 + 1)
                    fail("list of " + std::to_string(n) + " values runs past the end of the file");
                if (p.role == Role::FaceIndices) s.corners.clear();
                if (p.role == Role::StripIndices) s.strip.clear();
                for (std::int64_t k = 0; k < n; ++k) {
                    std::string_view t = token("list value");
                    if (p.role == Role::FaceIndices)
                        s.corners.push_back(
                            checkedIndex(in.parseInt(t, "face index"), vertexCount, "face index", fail));
                    else if (p.role == Role::StripIndices)
                        s.strip.push_back(
                            checkedStripIndex(in.parseInt(t, "strip index"), p.valueType, vertexCount, fail));
                    else
                        in.parseDouble(t, "list value");
                }
                if (p.role == Role::FaceIndices) s.appendFace();
                if (p.role == Role::StripIndices) s.appendStrip();
            }
            s.finishRecord(isFace, isEdge, colorType);
        }
    }
    if (!in.nextToken().empty()) s.out.notes.push_back("trailing text after the data ignored");
}

} // namespace

ImportedMesh readPly(std::span<const std::uint8_t> bytes, const std::string& name) {
    PlyHeader h = parseHeader(bytes, name);
    ImportedMesh out;
    out.format = h.encoding == PlyEncoding::Ascii
                     ? "ply ascii"
                     : (h.encoding == PlyEncoding::BinaryLittleEndian ? "ply binary_little_endian"
                                                                      : "ply binary_big_endian");
    out.warnings = std::move(h.warnings);
    if (h.vertexElement < 0) throwParseError(name, "no 'vertex' element in the header");
    const PlyElement& vertex = h.elements[std::size_t(h.vertexElement)];
    for (Role need : {Role::X, Role::Y, Role::Z}) {
        bool found = false;
        for (const PlyProperty& p : vertex.properties) found = found || p.role == need;
        if (!found)
            throwParseErrorAtLine(name, vertex.headerLine, "vertex element lacks an x, y or z property");
    }
    if (vertex.count >= kInvalidId) throwParseErrorAtLine(name, vertex.headerLine, "too many vertices");
    checkCountsFitFile(h, bytes.size() - h.dataOffset, name);
    // Decided by the header alone, so a point cloud is not read only to be refused. Mesh, as
    // for an OBJ without faces: the file is fine, it just holds nothing to encode.
    if (h.faceElement < 0 && h.stripElement < 0)
        throwMeshError(name + ": has no face or tristrips element (" + std::to_string(vertex.count) +
                       " points and no triangles)");
    for (auto [element, role] :
         {std::pair{h.faceElement, Role::FaceIndices}, std::pair{h.stripElement, Role::StripIndices}}) {
        if (element < 0) continue;
        const PlyElement& e = h.elements[std::size_t(element)];
        bool hasIndices = false;
        for (const PlyProperty& p : e.properties) hasIndices = hasIndices || p.role == role;
        if (!hasIndices)
            throwParseErrorAtLine(name, e.headerLine,
                                  e.name + " element has no vertex_indices list property");
    }

    out.mesh.positions.resize(std::size_t(vertex.count));
    out.verticesRead = vertex.count;
    const std::uint64_t faceCount = h.faceElement >= 0 ? h.elements[std::size_t(h.faceElement)].count : 0;
    out.mesh.triangles.reserve(std::size_t(faceCount));

    ReadState s{out, h};
    if (h.encoding == PlyEncoding::Ascii)
        readAscii(bytes, name, s);
    else
        readBinary(bytes, name, s);
    // A strip's triangles are its faces as stored: each is a face of the surface.
    out.facesRead = faceCount + s.stripTriangles;

    std::vector<std::string> ignored;
    for (std::size_t ei = 0; ei < h.elements.size(); ++ei) {
        const PlyElement& e = h.elements[ei];
        bool known = int(ei) == h.vertexElement || int(ei) == h.faceElement || int(ei) == h.stripElement;
        if (!known) {
            ignored.push_back("element " + TextScanner::show(e.name));
            continue;
        }
        // Colours are read for viewing only: to the mesh they are still ignored.
        for (const PlyProperty& p : e.properties)
            if (p.role == Role::Skip || p.role == Role::Red || p.role == Role::Green || p.role == Role::Blue)
                ignored.push_back(e.name + "." + TextScanner::show(p.name));
    }
    if (!ignored.empty()) {
        std::string note = "ignored:";
        for (const std::string& i : ignored) note += " " + i;
        out.notes.push_back(note);
    }
    if (s.droppedEdges > 0)
        out.notes.push_back(std::to_string(s.droppedEdges) + " edges with out-of-range vertices not shown");
    if (s.degenerateFaces > 0)
        out.notes.push_back(std::to_string(s.degenerateFaces) + " faces with fewer than 3 corners ignored");
    if (s.faceTriangles + s.degenerateFaces != faceCount)
        out.notes.push_back("polygons triangulated as fans");
    if (h.stripElement >= 0)
        out.notes.push_back(std::to_string(s.strips) + " triangle strips (tristrips) read as " +
                            std::to_string(s.stripTriangles) + " triangles");
    if (s.shortRuns > 0)
        out.notes.push_back(std::to_string(s.shortRuns) + " strip runs of fewer than 3 vertices ignored");
    return out;
}

} // namespace mrmesh
