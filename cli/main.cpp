// articula: the headless tool. Subcommands register themselves (command_registry.hpp).
#include <algorithm>
#include <clocale>
#include <cstdio>
#include <exception>
#include <map>

#include "articula/io/pending_temp_files.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/render/software_rasterizer.hpp"
#include "command_registry.hpp"

namespace articula::cli {

std::vector<CommandEntry>& registeredCommands() {
    static std::vector<CommandEntry> commands;
    return commands;
}

bool registerCommand(std::string name, std::string description, CommandSetup setup) {
    registeredCommands().push_back({std::move(name), std::move(description), std::move(setup)});
    return true;
}

}  // namespace articula::cli

int main(int argc, char** argv) {
    std::setlocale(LC_CTYPE, "");
    // Ctrl+C during `say -o` or `render -o` leaves no temporary file (exit 128 + signal).
    articula::removePendingTempFilesOnSignals();
    // Before any thread or GL context (render/software_rasterizer.hpp).
    articula::render::useSingleThreadedSoftwareRasterizer();
    using namespace articula::cli;
    CLI::App app{"articula: a B-spline face that speaks text (headless tool)", "articula"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "articula 0.1.0");
    auto& commands = registeredCommands();
    std::sort(commands.begin(), commands.end(),
              [](const CommandEntry& a, const CommandEntry& b) { return a.name < b.name; });
    std::map<CLI::App*, CommandRun> runs;
    for (auto& c : commands) {
        CLI::App* sub = app.add_subcommand(c.name, c.description);
        runs[sub] = c.setup(*sub);
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    for (auto& [sub, run] : runs) {
        if (!sub->parsed()) continue;
        try {
            return run();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "articula %s: %s\n", sub->get_name().c_str(),
                         articula::printable(e.what(), articula::Newlines::Keep).c_str());
            return 1;
        }
    }
    return 2;
}
