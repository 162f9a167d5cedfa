#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace huygens::cli {

namespace {
constexpr double kLogIntervalSeconds = 30.0;
}

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      lastLine_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(int done, int total, int first) {
    if (!enabled_ || total <= 0) return;
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const int doneHere = done - first;
    const double eta = doneHere > 0 ? elapsed * (total - done) / doneHere : 0.0;
    if (!terminal_) {
        if (std::chrono::duration<double>(now - lastLine_).count() < kLogIntervalSeconds || done >= total) return;
        lastLine_ = now;
        std::fprintf(stderr, "huygens: %s %d/%d (%.0f%%), %.0fs, ETA %.0fs\n", label_.c_str(), done, total,
                     100.0 * done / total, elapsed, eta);
        return;
    }
    constexpr int kWidth = 40;
    const int filled = int(double(done) / double(total) * kWidth);
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d  %.1fs, ETA %.1fs ", label_.c_str(), filled,
                 "########################################", kWidth - filled, "", done, total, elapsed, eta);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
}

}  // namespace huygens::cli
