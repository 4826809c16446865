// The range-coded base complex (format/BaseComplexCoding.cpp, spec/FORMAT.md §15) on
// arbitrary bytes. Input: vertex count seed (u16), face count seed (u16), then the code. Every
// input must give a status without crashing; an Ok result must be a valid K⁰, in its own coded
// order (re-encoding it renumbers nothing), and must decode again from its re-encoding to the
// same complex.
#include "format/BaseComplexCoding.h"
#include "format/BaseEdges.h"
#include "fuzz/FuzzCheck.h"

#include <cstddef>
#include <cstdint>
#include <vector>

using namespace mrmesh::format;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 4) return 0;
    // Small counts keep each input fast; the decoder's cost grows with what it decodes.
    const std::uint32_t m = 3 + (std::uint32_t(data[0]) | std::uint32_t(data[1]) << 8) % 4093;
    const std::uint32_t r = 1 + (std::uint32_t(data[2]) | std::uint32_t(data[3]) << 8) % 8192;
    BaseComplexChunk decoded;
    const Status s = decodeBaseComplex(data + 4, size - 4, m, r, decoded);
    if (!s.ok()) {
        MRMESH_FUZZ_CHECK(s.code == StatusCode::Invalid, "a hostile string is Invalid, not another failure");
        MRMESH_FUZZ_CHECK(decoded.faces.empty() && decoded.positions.empty(),
                          "a failed decode leaves nothing");
        return 0;
    }
    MRMESH_FUZZ_CHECK(decoded.faces.size() == r && decoded.positions.size() == m, "the stated counts");
    EdgeTable edges;
    MRMESH_FUZZ_CHECK(buildBaseEdges(decoded.faces, m, edges).ok(), "a valid K0");

    std::vector<std::uint8_t> again;
    BaseComplexOrder order;
    MRMESH_FUZZ_CHECK(encodeBaseComplex(decoded, again, order).ok(), "a decoded complex encodes");
    for (std::uint32_t i = 0; i < m; ++i)
        MRMESH_FUZZ_CHECK(order.inputVertex[i] == i, "vertices in coded order");
    for (std::uint32_t t = 0; t < r; ++t)
        MRMESH_FUZZ_CHECK(order.inputFace[t] == t && order.rotation[t] == 0, "faces in coded order");
    BaseComplexChunk twice;
    MRMESH_FUZZ_CHECK(decodeBaseComplex(again.data(), again.size(), m, r, twice).ok(),
                      "the re-encoding decodes");
    MRMESH_FUZZ_CHECK(twice.faces == decoded.faces && twice.positions == decoded.positions,
                      "to the same complex");
    return 0;
}
