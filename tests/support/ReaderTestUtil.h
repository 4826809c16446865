// Helpers for the importer tests: byte buffers from text, binary record builders, and
// checks that a call fails with a located parse error.
#pragma once

#include "convert/ImportedMesh.h"
#include "mesh/Error.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <span>
#include <string>
#include <vector>

namespace mrmesh::test {

// Four vertices, a quad and a triangle: the mesh the PLY and OFF fixtures store.
inline const std::vector<Vec3> kKnownPositions = {{0, 0, 0}, {1.5, 0, 0}, {1.5, 2.25, 0}, {0, 2.25, -0.125}};
inline const std::vector<Triangle> kKnownTriangles = {{0, 1, 2}, {0, 2, 3}, {3, 2, 1}};

inline void checkKnownMesh(const ImportedMesh& m) {
    CHECK(m.verticesRead == 4);
    CHECK(m.facesRead == 2);
    CHECK(m.mesh.positions == kKnownPositions);
    CHECK(m.mesh.triangles == kKnownTriangles);
}

inline std::vector<std::uint8_t> bytesOf(const std::string& s) {
    return {s.begin(), s.end()};
}

// Appends fixed-size values in a chosen byte order, to build binary PLY, OFF and STL files.
struct BinaryBuilder {
    std::vector<std::uint8_t> bytes;
    bool bigEndian = false;

    explicit BinaryBuilder(bool bigEndian_ = false) : bigEndian(bigEndian_) {}

    BinaryBuilder& text(const std::string& s) {
        for (char c : s) bytes.push_back(std::uint8_t(c));
        return *this;
    }
    template <class T> BinaryBuilder& put(T value) {
        std::uint8_t buf[sizeof(T)];
        std::memcpy(buf, &value, sizeof(T));
        const std::uint16_t one = 1;
        std::uint8_t first;
        std::memcpy(&first, &one, 1);
        bool hostBig = first == 0;
        if (hostBig != bigEndian)
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buf[i], buf[sizeof(T) - 1 - i]);
        for (std::uint8_t c : buf) bytes.push_back(c);
        return *this;
    }
};

// The Error(Parse) that `call` throws, after checking that its message names `file` and a
// line or byte position. Fails the test if nothing or something else is thrown.
inline std::string parseErrorMessage(const std::function<void()>& call, const std::string& file) {
    try {
        call();
    } catch (const Error& e) {
        std::string msg = e.what();
        CHECK(e.kind() == ErrorKind::Parse);
        CHECK_MESSAGE(msg.find(file + ": ") == 0, msg);
        CHECK_MESSAGE((msg.find(": line ") != std::string::npos || msg.find(": byte ") != std::string::npos),
                      msg);
        return msg;
    } catch (const std::exception& e) {
        FAIL("expected mrmesh::Error(Parse), got std::exception: " << e.what());
        return {};
    }
    FAIL("expected mrmesh::Error(Parse), nothing was thrown");
    return {};
}

// Every triangle refers to a stored vertex: the invariant every reader must keep.
inline bool indicesInRange(const ImportedMesh& m) {
    for (const auto& t : m.mesh.triangles)
        for (auto v : t)
            if (v >= m.mesh.positions.size()) return false;
    return true;
}

// A shared mesh read as a file gives the README's stored counts and format name.
struct StoredCounts {
    const char* file;
    std::uint64_t vertices, faces;
    const char* format;
};
inline void checkStoredCounts(const std::string& path, const StoredCounts& c,
                              ImportedMesh (*read)(const std::string&)) {
    CAPTURE(c.file);
    ImportedMesh m = read(path);
    CHECK(m.format == c.format);
    CHECK(m.verticesRead == c.vertices);
    CHECK(m.mesh.positions.size() == c.vertices);
    CHECK(m.facesRead == c.faces);
    CHECK(m.mesh.triangles.size() == c.faces);
    CHECK(indicesInRange(m));
}

inline bool hasNoteContaining(const ImportedMesh& m, const std::string& word) {
    for (const std::string& n : m.notes)
        if (n.find(word) != std::string::npos) return true;
    return false;
}

} // namespace mrmesh::test
