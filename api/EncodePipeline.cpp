#include "api/EncodePipeline.h"

#include "api/OptionText.h"
#include "codec/encode/EncodeMesh.h"
#include "mesh/Error.h"

namespace mrmesh {

void checkEncoderOptions(const EncoderOptions& o, const OptionNames& names) {
    if (o.maxLevel < 0 || o.maxLevel > 12)
        throw Error(ErrorKind::Usage, names.maxLevel + " must be between 0 and 12");
    if (o.featureAngleDegrees != 0 && !(o.featureAngleDegrees > 0 && o.featureAngleDegrees < 180))
        throw Error(ErrorKind::Usage,
                    names.featureAngle + " must be 0 (off) or a number of degrees in (0, 180)");
    if (o.creaseAngleDegrees != 0 && !(o.creaseAngleDegrees > 0 && o.creaseAngleDegrees < 180))
        throw Error(ErrorKind::Usage, "the crease angle must be 0 (off) or a number of degrees in (0, 180)");
}

void announceStage(const EncoderOptions& options, const std::string& stage) {
    bool go = true;
    if (options.progress) {
        try {
            go = options.progress(stage);
        } catch (const std::exception& e) {
            throw EncodeCancelled(std::string("cancelled: the progress callback threw: ") + e.what());
        } catch (...) {
            throw EncodeCancelled("cancelled: the progress callback threw");
        }
    }
    if (!go) throw EncodeCancelled("cancelled by the progress callback at '" + stage + "'");
    if (options.cancel && options.cancel->load()) throw EncodeCancelled("cancelled at '" + stage + "'");
}

std::vector<EncoderCheckpoint> checkpointRows(const format::Vector<format::Checkpoint>& checkpoints) {
    std::vector<EncoderCheckpoint> rows;
    for (const format::Checkpoint& c : checkpoints)
        rows.push_back({c.coefficients, c.faces, c.vertices, c.endOffset,
                        c.level == format::kNoLevel ? -1 : int(c.level), c.errorBound});
    return rows;
}

EncodedMesh encodePrepared(const EncoderInput& input, const EncoderOptions& o, const OptionNames& names) {
    checkEncoderOptions(o, names);
    EncodeOptions options;
    options.progressive.wavelet =
        o.wavelet == Wavelet::Lazy ? format::Wavelet::Lazy : format::Wavelet::Lifted;
    options.remesh.maxLevel = o.maxLevel;
    options.remesh.refinement.featureAngle = featureAngleRadians(o.featureAngleDegrees);
    options.remesh.base.creaseAngle = featureAngleRadians(o.creaseAngleDegrees);
    if (!o.fitKnots) options.remesh.fitting.maxRounds = 0;
    options.remesh.resampling.strategy = samplingStrategy(o.sampling);
    options.remesh.epsilon1 = o.eps1.absolute(input.diagonal);
    options.compression.epsilon2 = o.eps2.absolute(input.diagonal);
    if (!(options.remesh.epsilon1 > 0)) throw Error(ErrorKind::Usage, names.eps1 + " must be positive");
    if (!(options.compression.epsilon2 > 0)) throw Error(ErrorKind::Usage, names.eps2 + " must be positive");
    options.name = o.name;

    EncodeResult r =
        encodeMesh(input.mesh, options, [&](const std::string& stage) { announceStage(o, stage); });

    EncodedMesh out;
    EncoderStats& s = out.stats;
    const format::Header& h = r.file.header;
    const format::Checkpoint& last = r.file.checkpoints.back();
    s.inputFaces = input.mesh.triangles.size();
    s.tiles = r.remesh.base.stats.tiles;
    s.baseFaces = h.baseFaceCount;
    s.baseVertices = h.baseVertexCount;
    s.level = h.levels;
    s.remeshFaces = r.remesh.remesh.mesh.triangles.size();
    s.wavelet = o.wavelet;
    s.sampling = o.sampling;
    s.coefficients = h.coefficientCount;
    s.coefficientCandidates = r.compression.candidates;
    s.faces = last.faces;
    s.vertices = last.vertices;
    s.bytes = r.bytes.size();
    s.diagonal = input.diagonal;
    s.eps1Requested = options.remesh.epsilon1;
    s.eps1 = r.remesh.error.maxError; // exact; the file stores it rounded up to binary32
    s.eps2 = options.compression.epsilon2;
    s.eps2Achieved = r.compression.error;
    s.errorBound = last.errorBound;
    s.quantizationStep = r.compression.step;
    s.quantizationError = r.compression.quantizationError;
    s.checkpoints = checkpointRows(r.file.checkpoints);
    s.trivialBase = r.remesh.base.stats.usedTrivial;
    s.fallbackReason = r.remesh.base.stats.fallbackReason;
    s.creasesAligned = r.remesh.base.stats.creasesAligned;
    s.creaseFallbackReason = r.remesh.base.stats.creaseFallbackReason;
    s.errorPerLevel = r.remesh.errorPerLevel;
    s.knotFittingRounds = r.remesh.knotFittingRounds;
    if (r.remesh.refinement.used) {
        s.refinementRounds = r.remesh.refinement.rounds;
        s.tiledBaseFaces = r.remesh.refinement.baseFacesBefore;
        s.refinementTargetRaised = r.remesh.refinement.targetRaised;
    }
    s.seconds["clean"] = input.cleanSeconds;
    for (const auto& [name, seconds] : r.remesh.seconds) s.seconds["remesh_" + name] = seconds;
    for (const auto& [name, seconds] : r.seconds) s.seconds[name] = seconds;
    s.seconds["total"] = r.seconds.at("total") + input.cleanSeconds;
    out.bytes = std::move(r.bytes);
    return out;
}

} // namespace mrmesh
