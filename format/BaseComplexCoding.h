// The base complex K⁰ over the range coder (spec/FORMAT.md §15, the BASE chunk's content):
// connectivity as a traversal code, positions predicted across the traversal's gates.
// bench/coefficient-coding compares it with Draco on the same base meshes.
//
// The traversal numbers vertices and faces in the order it meets them, which is what makes
// the connectivity cheap (a face across a gate needs only its third vertex, and that is
// usually new or a neighbour on the border). The decoded numbering is therefore not the
// encoder's: encodeBaseComplex returns the correspondence, and an encoder renumbers its base
// complex to the coded order before anything is built on it (the §9 numbering of every level
// follows from K⁰'s).
//
// decodeBaseComplex is safe for untrusted input: the work and memory are linear in the counts
// the caller passes (which it has checked against its limits), every index is checked before
// use, and the result is a valid K⁰ (format/BaseEdges.h) or an error.
#pragma once

#include "format/MrmFile.h"
#include "format/Status.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mrmesh::format {

struct BaseComplexOrder {
    std::vector<std::uint32_t> inputVertex; // coded vertex i is the input's vertex inputVertex[i]
    std::vector<std::uint32_t> inputFace;   // coded face t is the input's face inputFace[t]
    // Coded corner k of face t is the input face's corner (k + rotation[t]) % 3.
    std::vector<std::uint8_t> rotation;
};

// Fails (Invalid) on a base complex that breaks the K⁰ rules of FORMAT.md §5. Never throws.
Status encodeBaseComplex(const BaseComplexChunk& base, std::vector<std::uint8_t>& out,
                         BaseComplexOrder& order);

// vertexCount and faceCount are those the header states; the coded complex must have exactly
// them. Never throws.
Status decodeBaseComplex(const std::uint8_t* data, std::size_t size, std::uint32_t vertexCount,
                         std::uint32_t faceCount, BaseComplexChunk& out);

} // namespace mrmesh::format
