// Progress of a render on stderr: a bar redrawn in place when stderr is a terminal, or one
// line per pass for logs and scripts; both give samples per second and the time left.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace lantern::cli {

enum class ProgressMode {
    bar,   // redrawn in place
    lines, // "lantern: pass 3: 24/64 spp, 1.2 Msamples/s, 3.1s left" per pass
    none,
};

// "auto" → bar when stderr is a terminal, else none; "bar", "lines", "none". InputError
// otherwise.
ProgressMode parse_progress_mode(const std::string& text);

class ProgressBar {
  public:
    // `pixels` per sample pass; `time_limit_s` > 0 when the render stops by time, which then
    // bounds the time left.
    ProgressBar(std::string label, uint64_t pixels, ProgressMode mode, double time_limit_s = 0.0);
    void update(uint32_t done, uint32_t total);
    void finish();

  private:
    std::string label_;
    uint64_t pixels_;
    ProgressMode mode_;
    double time_limit_s_;
    uint32_t passes_ = 0;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

std::string format_seconds(double s);

} // namespace lantern::cli
