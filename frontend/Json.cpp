#include "frontend/Json.h"

#include "api/EncodePipeline.h"
#include "api/OptionText.h"
#include "frontend/MrmInput.h"

namespace mrmesh {

nlohmann::json checkpointsJson(const std::vector<EncoderCheckpoint>& checkpoints) {
    nlohmann::json list = nlohmann::json::array();
    for (const EncoderCheckpoint& c : checkpoints)
        list.push_back({{"coefficients", c.coefficients},
                        {"faces", c.faces},
                        {"vertices", c.vertices},
                        {"bytes", c.bytes},
                        {"level", c.level},
                        {"error_bound", c.errorBound}});
    return list;
}

LevelSizes levelSizes(const format::MrmFile& file) {
    const format::Vector<format::Checkpoint>& cps = file.checkpoints;
    LevelSizes sizes;
    sizes.bytes.assign(std::size_t(file.header.levels), 0);
    sizes.coefficients.assign(std::size_t(file.header.levels), 0);
    for (std::size_t k = 1; k < cps.size(); ++k) {
        sizes.bytes[cps[k].level] += cps[k].endOffset - cps[k - 1].endOffset;
        sizes.coefficients[cps[k].level] += cps[k].coefficients - cps[k - 1].coefficients;
    }
    return sizes;
}

nlohmann::json infoJson(const format::MrmFile& file) {
    const format::Header& h = file.header;
    const LevelSizes sizes = levelSizes(file);
    nlohmann::json j;
    j["format_version"] = format::kFormatVersion;
    j["name"] = file.name;
    j["complete"] = file.complete;
    j["wavelet"] = waveletName(h.wavelet == format::Wavelet::Lifted ? Wavelet::Lifted : Wavelet::Lazy);
    j["levels"] = h.levels;
    j["base_vertices"] = h.baseVertexCount;
    j["base_faces"] = h.baseFaceCount;
    j["components"] = h.componentCount;
    j["coefficients"] = h.coefficientCount;
    j["diagonal"] = diagonalOf(h);
    j["box_min"] = h.boxMin;
    j["box_max"] = h.boxMax;
    j["eps1"] = h.epsilon1;
    j["eps2"] = h.epsilon2;
    j["quantization_step"] = h.baseStep;
    nlohmann::json sections = nlohmann::json::array();
    for (const format::ChunkExtent& c : file.chunks)
        sections.push_back({{"type", c.type}, {"offset", c.offset}, {"bytes", c.bytes}});
    j["sections"] = sections;
    nlohmann::json levels = nlohmann::json::array();
    for (int l = 0; l < h.levels; ++l)
        levels.push_back({{"level", l},
                          {"coefficients", sizes.coefficients[std::size_t(l)]},
                          {"bytes", sizes.bytes[std::size_t(l)]}});
    j["coefficient_levels"] = levels;
    j["checkpoints"] = checkpointsJson(checkpointRows(file.checkpoints));
    return j;
}

nlohmann::json encodeStatsJson(const EncoderStats& s) {
    nlohmann::json j;
    j["input_faces"] = s.inputFaces;
    j["tiles"] = s.tiles;
    j["base_faces"] = s.baseFaces;
    j["base_vertices"] = s.baseVertices;
    j["level"] = s.level;
    j["remesh_faces"] = s.remeshFaces;
    j["wavelet"] = waveletName(s.wavelet);
    j["sampling"] = samplingName(s.sampling);
    j["coefficients"] = s.coefficients;
    j["coefficient_candidates"] = s.coefficientCandidates;
    j["faces"] = s.faces;
    j["vertices"] = s.vertices;
    j["bytes"] = s.bytes;
    j["diagonal"] = s.diagonal;
    j["eps1_requested"] = s.eps1Requested;
    j["eps1"] = s.eps1;
    j["eps2"] = s.eps2;
    j["eps2_achieved"] = s.eps2Achieved;
    j["eps_bound"] = s.errorBound;
    j["quantization_step"] = s.quantizationStep;
    j["quantization_error"] = s.quantizationError;
    j["checkpoints"] = checkpointsJson(s.checkpoints);
    j["used_trivial_base"] = s.trivialBase;
    if (s.trivialBase) j["fallback_reason"] = s.fallbackReason;
    j["error_per_level"] = s.errorPerLevel;
    j["knot_fitting_rounds"] = s.knotFittingRounds;
    if (s.creasesAligned || !s.creaseFallbackReason.empty()) {
        j["creases"] = {{"aligned", s.creasesAligned}};
        if (!s.creasesAligned) j["creases"]["fallback_reason"] = s.creaseFallbackReason;
    }
    if (s.refinementRounds > 0)
        j["refinement"] = {{"rounds", s.refinementRounds},
                           {"base_faces_before", s.tiledBaseFaces},
                           {"target_level_raised", s.refinementTargetRaised}};
    j["seconds"] = s.seconds;
    return j;
}

} // namespace mrmesh
