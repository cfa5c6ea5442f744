#include "progress.h"

#include <cstdio>
#include <unistd.h>

namespace lantern::cli {

std::string format_seconds(double s) {
    char buf[32];
    if (s < 60.0)
        std::snprintf(buf, sizeof buf, "%.1fs", s);
    else if (s < 3600.0)
        std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
    else
        std::snprintf(buf, sizeof buf, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
    return buf;
}

ProgressBar::ProgressBar(std::string label, uint64_t pixels, bool enabled)
    : label_(std::move(label)), pixels_(pixels), enabled_(enabled && isatty(2)),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(uint32_t done, uint32_t total) {
    if (!enabled_ || total == 0) return;
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double fraction = double(done) / double(total);
    const int width = 30;
    int filled = int(fraction * width + 0.5);
    std::string bar(size_t(filled), '#');
    bar.resize(width, '.');
    double rate = elapsed > 0.0 ? double(done) * double(pixels_) / elapsed : 0.0;
    double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r%s [%s] %u/%u spp  %.2f Msamples/s  ETA %s   ", label_.c_str(),
                 bar.c_str(), done, total, rate * 1e-6, format_seconds(eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

} // namespace lantern::cli
