// Runs the built `mrmesh` binary the way a user would and captures what it prints.
#pragma once

#include <string>
#include <vector>

namespace mrmesh::test {

struct CliResult {
    int exitCode = -1;
    std::string out; // stdout
    std::string err; // stderr
};

// Arguments are passed without a shell, so paths need no quoting.
CliResult runCli(const std::vector<std::string>& args);

} // namespace mrmesh::test
