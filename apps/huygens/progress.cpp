#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace huygens::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(int done, int total) {
    if (!enabled_ || total <= 0) return;
    constexpr int kWidth = 40;
    const double fraction = double(done) / double(total);
    const int filled = int(fraction * kWidth);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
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
