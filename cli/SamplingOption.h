// --sampling for the commands that remesh (Eck et al. §7, §7.1).
#pragma once

#include "codec/encode/remesh/resampling/Resampling.h"
#include "mesh/Error.h"

#include <string>

namespace mrmesh::cli {

inline SamplingStrategy parseSampling(const std::string& s) {
    if (s == "hybrid") return SamplingStrategy::Hybrid;
    if (s == "param" || s == "parametric") return SamplingStrategy::Parametric;
    if (s == "geom" || s == "geometric") return SamplingStrategy::Geometric;
    throw Error(ErrorKind::Usage, "--sampling: '" + s + "' is not hybrid, param or geom");
}

} // namespace mrmesh::cli
