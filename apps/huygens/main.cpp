// huygens: render glTF scenes with wave-optical light transport (see docs/cli.md).
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "huygens/error.hpp"
#include "interruption.hpp"
#include "render_args.hpp"

int main(int argc, char** argv) {
    using namespace huygens;
    const cli::SignalHandling signals;  // from the start: a signal never meets the default handler
    CLI::App app{"huygens: wave-optical Physical Light Transport renderer for glTF scenes", "huygens"};
    app.set_version_flag("--version", versionString());
    app.require_subcommand(1);
    // One line, like every other error; --help has the details.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("huygens: error: ") + e.what() + " (see --help)\n";
    });
    const cli::Command render = cli::addRenderCommand(app);
    const cli::Command reference = cli::addReferenceCommand(app);
    const cli::Command devices = cli::addDevicesCommand(app);
    const cli::Command bench = cli::addBenchCommand(app);
    const cli::Command compare = cli::addCompareCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (app.got_subcommand("render")) return render();
        if (app.got_subcommand("reference")) return reference();
        if (app.got_subcommand("devices")) return devices();
        if (app.got_subcommand("bench")) return bench();
        if (app.got_subcommand("compare")) return compare();
    } catch (const OptionError& e) {
        std::fprintf(stderr, "huygens: error: %s\n", cli::describeWithFlags(e).c_str());
        return 1;
    } catch (const Error& e) {
        std::fprintf(stderr, "huygens: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "huygens: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
