#include "cli/MrmInput.h"

namespace mrmesh::cli {

std::array<CLI::Option*, 3> addLodOptions(CLI::App& cmd, LodChoice& choice) {
    CLI::Option* level =
        cmd.add_option("--level", choice.level, "Uniform subdivision level j (0 = base complex)");
    CLI::Option* tolerance =
        cmd.add_option("--tolerance", choice.tolerance,
                       "Smallest prefix whose bound meets this: absolute, or % of the diagonal");
    CLI::Option* faces =
        cmd.add_option("--faces", choice.faces, "Largest checkpoint with at most this many faces");
    level->excludes(tolerance, faces);
    tolerance->excludes(faces);
    return {level, tolerance, faces};
}

} // namespace mrmesh::cli
