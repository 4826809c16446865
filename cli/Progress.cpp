#include "cli/Progress.h"

#include <cstdio>
#include <unistd.h>

namespace mrmesh::cli {

Progress::Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}

Progress::~Progress() {
    done();
}

void Progress::stage(const std::string& name) {
    done();
    if (!enabled_) return;
    name_ = name;
    start_ = std::chrono::steady_clock::now();
    std::fprintf(stderr, "%s ...", name_.c_str());
    std::fflush(stderr);
    open_ = true;
}

void Progress::done() {
    if (!open_) return;
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r%s: %.2f s\n", name_.c_str(), s);
    open_ = false;
}

} // namespace mrmesh::cli
