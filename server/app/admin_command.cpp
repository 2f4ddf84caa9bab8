// clicker admin add-user NAME: create a researcher account. The password is
// asked twice on a terminal without echo, or read as one line from stdin
// (for scripts: `printf '%s\n' "$pw" | clicker admin add-user alice`).
#include "server/app/admin_rights.hpp"
#include "server/app/commands.hpp"
#include "server/app/password_prompt.hpp"
#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/storage/database.hpp"
#include "server/storage/file_owner.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace clicker::app {

namespace {

int run_admin(const cli::ParsedArgs& args)
{
    const auto& words = args.positionals();
    if (words.size() == 1 && words[0] == "withdraw") {
        return run_withdraw(args);
    }
    if (words.size() == 1 && words[0] == "unlink-ids") {
        return run_unlink_ids(args);
    }
    if (words.size() != 2 || words[0] != "add-user") {
        std::cerr << "clicker admin: usage: clicker admin add-user NAME | withdraw | unlink-ids [options]\n";
        return 2;
    }
    for (const auto& o : admin_rights_options()) {
        if (args.has(o.name)) {
            std::cerr << "clicker admin: add-user takes only --db (--" << o.name << " is for withdraw, unlink-ids)\n";
            return 2;
        }
    }
    const std::string& name = words[1];
    if (!auth::valid_researcher_name(name)) {
        std::cerr << "clicker admin: a name has 1 to 64 characters from A-Z a-z 0-9 . _ -\n";
        return 2;
    }
    const auto password = read_password("clicker admin");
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
    std::vector<cli::OptionSpec> options{{"db", "FILE", "the SQLite file (default: data/clicker.sqlite)"}};
    for (auto& o : admin_rights_options()) {
        options.push_back(std::move(o));
    }
    Command c{cli::CommandSpec{"admin",
                               "Researcher accounts and participants' rights. 'add-user NAME' asks for a password (or "
                               "reads one line from stdin) and stores its Argon2id hash. 'withdraw' deletes every row of "
                               "one participant (--participant or --external-id) and keeps a tombstone. 'unlink-ids' "
                               "deletes a study's panel ids once they are paid (--study, --before, --force). While a "
                               "server holds the database, withdraw and unlink-ids go through it (--user).",
                               options,
                               {},
                               {}},
              run_admin};
    c.spec.positional_name = "add-user NAME | withdraw | unlink-ids";
    c.spec.positional_help = "the action (and for add-user the researcher's name: 1-64 of A-Z a-z 0-9 . _ -)";
    return c;
}

} // namespace clicker::app
