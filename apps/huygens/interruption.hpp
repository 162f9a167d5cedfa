// SIGINT and SIGTERM in the commands that render and write (docs/cli.md "Signals").
// While a scene loads or shaders compile there is nothing to clean up: the process ends
// at once with 128 + the signal (130, 143) and one message line. While a command renders
// or writes (inside a Deferral) the signal is only recorded: the command stops at its
// next boundary (a sample round, a frame), after the write in progress has renamed its
// file into place, so no output is ever half-written and no temporary file is left.
#pragma once

namespace huygens::cli {

// Installs the handlers for its lifetime (main's); restores the previous ones after.
class SignalHandling {
public:
    SignalHandling();
    ~SignalHandling();
    SignalHandling(const SignalHandling&) = delete;
    SignalHandling& operator=(const SignalHandling&) = delete;
};

// Signals are recorded instead of ending the process while one exists.
class Deferral {
public:
    Deferral();
    ~Deferral();
    Deferral(const Deferral&) = delete;
    Deferral& operator=(const Deferral&) = delete;
};

// Thrown at a boundary after a recorded signal; the command turns it into its exit.
struct Interrupted {
    int signal;
};

// The recorded signal, 0 if none.
int pendingSignal();
// Throws Interrupted if a signal was recorded.
void stopIfInterrupted();
// "SIGINT" / "SIGTERM".
const char* signalName(int signal);

}  // namespace huygens::cli
