#pragma once
// The subcommands of `clicker`. Each lives in its own <name>_command.cpp and
// exposes a spec (for parsing and --help) and a function that runs it.

#include "server/cli/command_line.hpp"

#include <functional>
#include <string>
#include <vector>

namespace clicker::app {

struct Command {
    cli::CommandSpec spec;
    std::function<int(const cli::ParsedArgs&)> run;
};

// Every subcommand, in the order --help lists them.
[[nodiscard]] const std::vector<Command>& all_commands();

// Parses argv for the command, prints help or a one-line error (exit 2), or runs it.
int run_command(const Command& command, const std::vector<std::string>& argv);

[[nodiscard]] std::string overview_help();

// Defined in the <name>_command.cpp files.
Command serve_command();
Command export_command();
Command replay_burlap_command();
Command check_command();
Command admin_command();
Command simulate_command();
Command fit_trainers_command();
Command backup_command();
Command health_command();

} // namespace clicker::app
