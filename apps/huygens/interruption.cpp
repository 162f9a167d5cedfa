#include "interruption.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace huygens::cli {
namespace {

volatile std::sig_atomic_t recorded = 0;
volatile std::sig_atomic_t deferring = 0;
struct sigaction previousInt {
}, previousTerm{};

extern "C" void onSignal(int signal) {
    if (deferring) {
        recorded = signal;
        return;
    }
    // Only async-signal-safe calls here: write(2) and _exit(2).
    const char* message = signal == SIGINT ? "huygens: interrupted (SIGINT); nothing written\n"
                                           : "huygens: interrupted (SIGTERM); nothing written\n";
    [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, message, std::strlen(message));
    ::_exit(128 + signal);
}

}  // namespace

SignalHandling::SignalHandling() {
    recorded = 0;
    deferring = 0;
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
}

SignalHandling::~SignalHandling() {
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
}

Deferral::Deferral() { deferring = 1; }
Deferral::~Deferral() { deferring = 0; }

int pendingSignal() { return recorded; }

void stopIfInterrupted() {
    if (recorded) throw Interrupted{recorded};
}

const char* signalName(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

}  // namespace huygens::cli
