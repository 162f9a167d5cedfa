// Progress on stderr: a one-line bar redrawn in place on a terminal; elsewhere (a log
// file, a CI job) a plain line at most every 30 s, so long runs show they are alive
// and short ones print nothing.
#pragma once
#include <chrono>
#include <string>

namespace huygens::cli {

class ProgressBar {
public:
    ProgressBar(std::string label, bool enabled);
    ~ProgressBar();
    // `done` of `total` work items; `first` of them were done before this run (a
    // resumed reference), so the ETA is measured on the rest.
    void update(int done, int total, int first = 0);
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    std::string label_;
    bool enabled_;
    bool terminal_;
    bool drawn_ = false;
    Clock::time_point start_;
    Clock::time_point lastLine_;
};

}  // namespace huygens::cli
