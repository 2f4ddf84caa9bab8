#pragma once
// clicker admin withdraw | unlink-ids: the consent form's promises from the
// command line (docs/OPERATIONS.md, "Withdrawal and unlinking"). While a
// server holds the database (its lock file says so), the command goes
// through that server (researcher_call.hpp), which ends a live session
// first; otherwise it takes the lock itself and changes the file directly.
// Both ways run the same functions (server/withdrawal/).

#include "server/cli/command_line.hpp"

#include <vector>

namespace clicker::app {

// The options admin_command adds to its spec for these actions.
[[nodiscard]] std::vector<cli::OptionSpec> admin_rights_options();

int run_withdraw(const cli::ParsedArgs& args);
int run_unlink_ids(const cli::ParsedArgs& args);

} // namespace clicker::app
