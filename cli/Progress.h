// Stage messages on stderr, only when stderr is a terminal and --quiet is off, so that
// scripts and logs stay clean.
#pragma once

#include <chrono>
#include <string>

namespace mrmesh::cli {

class Progress {
  public:
    explicit Progress(bool quiet);
    ~Progress();
    void stage(const std::string& name);
    void done();

  private:
    bool enabled_;
    bool open_ = false;
    std::string name_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace mrmesh::cli
