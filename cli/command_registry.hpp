#pragma once
// Each `articula` subcommand lives in its own file and registers itself here at start-up,
// so adding a command never touches main.cpp.
//
//   static const bool registered = articula::cli::registerCommand(
//       "validate", "Check pose libraries", [](CLI::App& sub) {
//           auto files = std::make_shared<std::vector<std::string>>();
//           sub.add_option("FILE", *files)->required();
//           return [files] { return runValidate(*files); };  // exit code
//       });
//
// Exit codes: 0 success, 1 the input was bad (invalid file, ...), 2 bad usage (CLI11 does
// that for option errors), 3 an environment failure (cannot write, no GL, ffmpeg missing).
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace articula::cli {

using CommandRun = std::function<int()>;
using CommandSetup = std::function<CommandRun(CLI::App& sub)>;

struct CommandEntry {
    std::string name;
    std::string description;
    CommandSetup setup;
};

bool registerCommand(std::string name, std::string description, CommandSetup setup);
std::vector<CommandEntry>& registeredCommands();

}  // namespace articula::cli
