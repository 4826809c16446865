#include "cli/EncoderInput.h"

#include "cli/ReadInput.h"

namespace mrmesh::cli {

EncoderInput readEncoderInput(const std::string& path, Progress& progress, bool quiet) {
    progress.stage("reading " + path);
    ImportedMesh imported = readInputMesh(path, quiet, &progress);
    progress.stage("cleaning");
    return prepareEncoderInput(imported.mesh, path);
}

} // namespace mrmesh::cli
