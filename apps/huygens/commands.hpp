// The CLI's subcommands. Each registers its options on the app and returns the function
// to run when it was chosen; that function returns the process exit code.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

#include "huygens/engine.hpp"

namespace huygens::cli {

using Command = std::function<int()>;

// Shared by every subcommand that opens a device.
struct DeviceOptions {
    int device = -1;
    bool validation = false;
    bool wholeShaders = false;  // EngineOptions::pruneShaders off
    void add(CLI::App& command);
    EngineOptions engineOptions() const;  // environment first, flags override
};

// Turns the engine's validation messages into the exit status: tests fail on any.
int validationStatus(const Engine& engine, int status);

Command addRenderCommand(CLI::App& app);
Command addReferenceCommand(CLI::App& app);
Command addDevicesCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addCompareCommand(CLI::App& app);  // no device

}  // namespace huygens::cli
