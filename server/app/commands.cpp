#include "server/app/commands.hpp"

#include <iostream>
#include <sstream>

namespace clicker::app {

const std::vector<Command>& all_commands()
{
    static const std::vector<Command> commands{serve_command(), check_command(), export_command(), replay_burlap_command(),
                                                admin_command(), simulate_command(), fit_trainers_command(),
                                                backup_command(), health_command()};
    return commands;
}

int run_command(const Command& command, const std::vector<std::string>& argv)
{
    const cli::ParseResult parsed = cli::parse(command.spec, argv);
    if (parsed.help_requested) {
        std::cout << cli::help_text(command.spec);
        return 0;
    }
    if (!parsed.args) {
        std::cerr << "clicker " << command.spec.name << ": " << parsed.error << "\n";
        return 2;
    }
    return command.run(*parsed.args);
}

std::string overview_help()
{
    std::ostringstream out;
    out << "usage: clicker SUBCOMMAND [options]\n\n"
           "Clicker hosts interactive reinforcement-learning user studies.\n\nsubcommands:\n";
    for (const auto& c : all_commands()) {
        out << "  " << c.spec.name << std::string(c.spec.name.size() < 16 ? 16 - c.spec.name.size() : 1, ' ')
            << c.spec.summary << "\n";
    }
    out << "\n'clicker SUBCOMMAND --help' explains every option of a subcommand.\n";
    return out.str();
}

} // namespace clicker::app
