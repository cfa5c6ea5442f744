// A progress bar with rate and ETA on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace lantern::cli {

class ProgressBar {
  public:
    ProgressBar(std::string label, uint64_t pixels, bool enabled);
    void update(uint32_t done, uint32_t total);
    void finish();

  private:
    std::string label_;
    uint64_t pixels_;
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

std::string format_seconds(double s);

} // namespace lantern::cli
