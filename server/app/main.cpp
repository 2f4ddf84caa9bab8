// clicker: one executable, one subcommand per task a researcher runs.
#include "server/app/commands.hpp"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    using namespace clicker::app;
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << overview_help();
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        std::cout << "clicker " << CLICKER_VERSION << "\n";
        return 0;
    }
    for (const auto& command : all_commands()) {
        if (command.spec.name == args[0]) {
            return run_command(command, std::vector<std::string>(args.begin() + 1, args.end()));
        }
    }
    std::cerr << "clicker: unknown subcommand '" << args[0] << "' (see 'clicker --help')\n";
    return 2;
}
