// clicker admin add-user NAME: create a researcher account. The password is
// asked twice on a terminal without echo, or read as one line from stdin
// (for scripts: `printf '%s\n' "$pw" | clicker admin add-user alice`).
#include "server/app/commands.hpp"
#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/storage/database.hpp"
#include "server/storage/file_owner.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <string>

namespace clicker::app {

namespace {

// One line from stdin; on a terminal with echo switched off meanwhile.
std::optional<std::string> read_secret_line(const char* prompt, bool terminal)
{
    termios saved{};
    if (terminal) {
        std::cerr << prompt << std::flush;
        tcgetattr(STDIN_FILENO, &saved);
        termios quiet = saved;
        quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
        tcsetattr(STDIN_FILENO, TCSANOW, &quiet);
    }
    std::string line;
    const bool ok = static_cast<bool>(std::getline(std::cin, line));
    if (terminal) {
        tcsetattr(STDIN_FILENO, TCSANOW, &saved);
        std::cerr << "\n";
    }
    if (!ok) {
        return std::nullopt;
    }
    if (!line.empty() && line.back() == '\r') {
        line.pop_back();
    }
    return line;
}

std::optional<std::string> read_password()
{
    const bool terminal = isatty(STDIN_FILENO) != 0;
    auto first = read_secret_line("Password: ", terminal);
    if (!first) {
        std::cerr << "clicker admin: no password given\n";
        return std::nullopt;
    }
    if (terminal) {
        const auto again = read_secret_line("Password again: ", terminal);
        if (!again || *again != *first) {
            std::cerr << "clicker admin: the two passwords differ\n";
            return std::nullopt;
        }
    }
    if (first->size() < auth::minimum_password_length || first->size() > auth::maximum_password_length) {
        std::cerr << "clicker admin: the password must have " << auth::minimum_password_length << " to "
                  << auth::maximum_password_length << " characters\n";
        return std::nullopt;
    }
    return first;
}

int run_admin(const cli::ParsedArgs& args)
{
    const auto& words = args.positionals();
    if (words.size() != 2 || words[0] != "add-user") {
        std::cerr << "clicker admin: usage: clicker admin add-user NAME [--db FILE]\n";
        return 2;
    }
    const std::string& name = words[1];
    if (!auth::valid_researcher_name(name)) {
        std::cerr << "clicker admin: a name has 1 to 64 characters from A-Z a-z 0-9 . _ -\n";
        return 2;
    }
    const auto password = read_password();
    if (!password) {
        return 2;
    }
    const std::string db_file = args.get_or("db", "data/clicker.sqlite");
    try {
        const std::string hash = auth::hash_password(*password);
        auto db = storage::open_database(db_file, storage::Access::read_write);
        if (!db->tableExists("researchers")) {
            std::cerr << "clicker admin: this database has no researcher tables (schema too old)\n";
            return 1;
        }
        SQLite::Transaction tx(*db);
        auth::add_researcher(*db, name, hash, clock::wall_now_us());
        tx.commit();
    } catch (const std::exception& e) {
        storage::give_to_folder_owner(db_file);
        std::cerr << "clicker admin: " << e.what() << "\n";
        return 1;
    }
    // Run with sudo, the file (or its -wal, -shm, folder) would be root's,
    // and the service user could no longer save anything.
    storage::give_to_folder_owner(db_file);
    std::cout << "researcher '" << name << "' added\n";
    return 0;
}

} // namespace

Command admin_command()
{
    Command c{cli::CommandSpec{"admin",
                               "Manage researcher accounts: 'add-user NAME' asks for a password (or reads one line from "
                               "stdin) and stores its Argon2id hash.",
                               {
                                   {"db", "FILE", "the SQLite file (default: data/clicker.sqlite)"},
                               },
                               {},
                               {}},
              run_admin};
    c.spec.positional_name = "add-user NAME";
    c.spec.positional_help = "the action and the researcher's name (1-64 of A-Z a-z 0-9 . _ -)";
    return c;
}

} // namespace clicker::app
