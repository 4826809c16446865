// The encoder behind `mrmesh encode` and mrmesh::encode (api/Encoder.cpp): the options of
// <mrmesh/encoder.h> checked and resolved against the cleaned mesh, encodeMesh, and the
// statistics `--stats` reports. One place, so the CLI and the library write the same bytes
// and say the same things.
#pragma once

#include "api/EncoderInput.h"
#include "format/MrmFile.h"

#include <mrmesh/encoder.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrmesh {

// How a front end spells the options in its messages: the CLI "--eps1", the library and
// Python "eps1".
struct OptionNames {
    std::string eps1 = "eps1", eps2 = "eps2", maxLevel = "max_level", featureAngle = "feature_angle";
};

// Error(Usage) for maxLevel or featureAngleDegrees out of range. The tolerances are checked
// by encodePrepared once the diagonal resolves them.
void checkEncoderOptions(const EncoderOptions& options, const OptionNames& names);

// The progress callback returned false (or threw), or the cancel flag was set.
class EncodeCancelled : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Tells options.progress that `stage` starts; EncodeCancelled when it or options.cancel says stop.
void announceStage(const EncoderOptions& options, const std::string& stage);

struct EncodedMesh {
    std::vector<std::uint8_t> bytes;
    EncoderStats stats;
};

// Error(Usage) when a tolerance is not positive once resolved, Error(Mesh) when ε1 cannot be
// met; EncodeCancelled.
EncodedMesh encodePrepared(const EncoderInput& input, const EncoderOptions& options,
                           const OptionNames& names);

// The checkpoint table as <mrmesh/encoder.h> reports it.
std::vector<EncoderCheckpoint> checkpointRows(const format::Vector<format::Checkpoint>& checkpoints);

} // namespace mrmesh
