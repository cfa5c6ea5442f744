#include "progress.h"

#include "core/error.h"

#include <algorithm>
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

ProgressMode parse_progress_mode(const std::string& text) {
    if (text == "auto") return isatty(2) ? ProgressMode::bar : ProgressMode::none;
    if (text == "bar") return ProgressMode::bar;
    if (text == "lines") return ProgressMode::lines;
    if (text == "none") return ProgressMode::none;
    throw InputError("--progress '" + text + "': expected auto, bar, lines or none");
}

ProgressBar::ProgressBar(std::string label, uint64_t pixels, ProgressMode mode, double time_limit_s)
    : label_(std::move(label)), pixels_(pixels), mode_(mode), time_limit_s_(time_limit_s),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(uint32_t done, uint32_t total) {
    passes_++;
    if (mode_ == ProgressMode::none || total == 0) return;
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double fraction = double(done) / double(total);
    double rate = elapsed > 0.0 ? double(done) * double(pixels_) / elapsed : 0.0;
    double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    if (time_limit_s_ > 0.0) {
        // The time limit usually ends the render first; the bar then tracks time.
        eta = std::min(eta, std::max(0.0, time_limit_s_ - elapsed));
        fraction = std::max(fraction, std::min(1.0, elapsed / time_limit_s_));
    }
    std::string done_text = time_limit_s_ > 0.0 && total >= (1u << 24)
                                ? std::to_string(done) + " spp"
                                : std::to_string(done) + "/" + std::to_string(total) + " spp";
    if (mode_ == ProgressMode::lines) {
        std::fprintf(stderr, "lantern: pass %u: %s, %.2f Msamples/s, %s left\n", passes_,
                     done_text.c_str(), rate * 1e-6, format_seconds(eta).c_str());
        std::fflush(stderr);
        return;
    }
    const int width = 30;
    int filled = std::clamp(int(fraction * width + 0.5), 0, width);
    std::string bar(size_t(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r%s [%s] %s  %.2f Msamples/s  ETA %s   ", label_.c_str(), bar.c_str(),
                 done_text.c_str(), rate * 1e-6, format_seconds(eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

} // namespace lantern::cli
