#include "server/app/admin_rights.hpp"

#include "server/app/password_prompt.hpp"
#include "server/app/researcher_call.hpp"
#include "server/clock/wall_clock.hpp"
#include "server/storage/database.hpp"
#include "server/storage/database_lock.hpp"
#include "server/storage/file_owner.hpp"
#include "server/storage/migrations.hpp"
#include "server/withdrawal/withdrawal_request.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <iostream>

namespace clicker::app {

namespace {

using nlohmann::json;

constexpr const char* who = "clicker admin";
constexpr const char* default_db = "data/clicker.sqlite";

// Exit codes: 0 done, 1 failed, 2 usage, 3 refused (unfinished participations).
constexpr int refused_exit = 3;

// Where the request goes: the server named or holding the database, or none (offline).
struct Destination {
    std::optional<ServerAddress> server;
    std::string problem;
};

Destination destination_of(const cli::ParsedArgs& args, const std::string& db_file)
{
    if (const auto url = args.get("server")) {
        const auto server = parse_server_url(*url);
        if (!server) {
            return {std::nullopt, "--server takes http://HOST:PORT[/prefix], the server's --listen address"};
        }
        return {server, ""};
    }
    std::string holder;
    if (storage::DatabaseLock::held_by_another(db_file, holder)) {
        const auto server = server_of_lock_holder(holder);
        if (!server) {
            return {std::nullopt, "another process holds " + db_file + " (" + holder + "); wait for it to finish"};
        }
        return {server, ""};
    }
    return {std::nullopt, ""};
}

int through_server(const ServerAddress& server, const cli::ParsedArgs& args, const std::string& path, const json& body,
                   const std::function<void(const json&)>& print)
{
    const auto user = args.get("user");
    if (!user) {
        std::cerr << who << ": a server on " << server.host << ":" << server.port
                  << " holds the database; this goes through it: add --user NAME (a researcher; the password is "
                     "read from stdin)\n";
        return 2;
    }
    const auto password = read_password(who, false);
    if (!password) {
        return 2;
    }
    const CallResult r = call_as_researcher(server, *user, *password, path, body);
    if (r.status == 0) {
        std::cerr << who << ": " << r.error << "\n";
        return 1;
    }
    if (r.status != 200) {
        const std::string why = r.body.is_object() && r.body.contains("error") && r.body["error"].is_string()
                                    ? r.body["error"].get<std::string>()
                                    : r.error;
        std::cerr << who << ": the server answered " << r.status << ": " << why << "\n";
        return r.status == 409 ? refused_exit : 1;
    }
    print(r.body);
    return 0;
}

// Runs `work` in one transaction on the file, holding its lock (no server can start meanwhile).
int offline(const std::string& db_file, const std::string& action, const std::function<int(SQLite::Database&)>& work)
{
    if (!std::filesystem::exists(db_file)) {
        std::cerr << who << ": there is no database at " << db_file << "\n";
        return 1;
    }
    std::string problem;
    const auto lock = storage::DatabaseLock::acquire(
        db_file, "pid " + std::to_string(::getpid()) + ", clicker admin " + action, problem);
    if (!lock) {
        std::cerr << who << ": " << problem << "\n";
        return 1;
    }
    int status = 1;
    try {
        auto db = storage::open_database(db_file, storage::Access::read_write);
        storage::apply_migrations(*db, storage::embedded_migrations());
        SQLite::Transaction tx(*db);
        status = work(*db);
        if (status == 0) {
            tx.commit();
        }
    } catch (const std::exception& e) {
        std::cerr << who << ": " << e.what() << "\n";
        status = 1;
    }
    // Run with sudo, the files would be root's and the service could not write them.
    storage::give_to_folder_owner(db_file);
    return status;
}

// One action of these two: through the server holding the database (or
// named by --server), else offline on the file.
struct Action {
    std::string name;  // "withdraw"
    std::string route; // "/api/researcher/withdraw"
    json body;
    std::function<void(const json&)> print;
    std::function<int(SQLite::Database&)> offline;
};

int dispatch(const cli::ParsedArgs& args, const Action& action)
{
    const std::string db_file = args.get_or("db", default_db);
    const Destination to = destination_of(args, db_file);
    if (!to.problem.empty()) {
        std::cerr << who << ": " << to.problem << "\n";
        return 1;
    }
    if (to.server) {
        return through_server(*to.server, args, action.route, action.body, action.print);
    }
    return offline(db_file, action.name, action.offline);
}

void print_withdrawn(const json& answer)
{
    std::cout << "participant " << answer.value("withdrawn", "") << " withdrawn from " << answer.value("study", "")
              << ": " << answer.value("rows_deleted", 0) << " rows deleted\n";
}

void print_unlinked(const json& answer)
{
    std::cout << answer.value("removed", 0) << " panel ids removed (" << answer.value("unfinished", 0)
              << " of those participations had not finished)\n";
}

} // namespace

std::vector<cli::OptionSpec> admin_rights_options()
{
    return {
        {"participant", "UUID", "withdraw: the participant's research id (participants.csv)"},
        {"external-id", "ID", "withdraw: the panel's id instead (e.g. the Prolific PID)"},
        {"source", "NAME", "withdraw: the panel of --external-id: prolific (default), panel, mturk"},
        {"study", "NAME", "the study (unlink-ids: required; withdraw: when an id is in several)"},
        {"reason", "TEXT", "withdraw: why, kept in the tombstone (default: at the participant's request)"},
        {"before", "DATE", "unlink-ids: only participations started before DATE (YYYY-MM-DD, UTC)"},
        {"force", "", "unlink-ids: also unlink participations that have not finished"},
        {"server", "URL", "withdraw, unlink-ids: the running server (default: the one holding --db)"},
        {"user", "NAME", "withdraw, unlink-ids: the researcher to sign in as while a server runs"},
    };
}

int run_withdraw(const cli::ParsedArgs& args)
{
    json body = json::object();
    const std::pair<const char*, const char*> fields[] = {
        {"participant", "participant_id"}, {"external-id", "external_id"}, {"source", "source"},
        {"study", "study"},                {"reason", "reason"}};
    for (const auto& [option, key] : fields) {
        if (const auto v = args.get(option)) {
            body[key] = *v;
        }
    }
    std::string problem;
    const auto request = withdrawal::parse_withdrawal(body, problem);
    if (!request) {
        std::cerr << who << " withdraw: " << problem << " (--participant UUID or --external-id ID)\n";
        return 2;
    }
    return dispatch(args, {"withdraw", "/api/researcher/withdraw", withdrawal::to_json(*request), print_withdrawn,
                           [&](SQLite::Database& db) {
                               std::string missing;
                               const auto found = withdrawal::find_participant(db, request->target, missing);
                               if (!found) {
                                   std::cerr << who << ": " << missing << "\n";
                                   return 1;
                               }
                               const std::size_t rows = withdrawal::erase_participant(
                                   db, *found, request->reason, "cli", clock::wall_now_us());
                               print_withdrawn({{"withdrawn", found->participant_id},
                                                {"study", found->study},
                                                {"rows_deleted", rows}});
                               return 0;
                           }});
}

int run_unlink_ids(const cli::ParsedArgs& args)
{
    withdrawal::UnlinkRequest request;
    request.study = args.get_or("study", "");
    request.force = args.has("force");
    request.unlinked_by = "cli";
    if (request.study.empty()) {
        std::cerr << who << " unlink-ids: name the study with --study NAME\n";
        return 2;
    }
    if (const auto before = args.get("before")) {
        request.before_us = withdrawal::parse_utc_date(*before);
        if (!request.before_us) {
            std::cerr << who << " unlink-ids: --before takes a date as YYYY-MM-DD\n";
            return 2;
        }
    }
    return dispatch(args, {"unlink-ids", "/api/researcher/unlink-ids", withdrawal::to_json(request), print_unlinked,
                           [&](SQLite::Database& db) {
                               const auto report = withdrawal::unlink_panel_ids(db, request, clock::wall_now_us());
                               if (report.refused) {
                                   std::cerr << who << ": " << report.unfinished
                                             << " of these participations have not finished, so nobody has paid them "
                                                "yet; nothing was changed (wait, or add --force)\n";
                                   return refused_exit;
                               }
                               print_unlinked({{"removed", report.removed}, {"unfinished", report.unfinished}});
                               return 0;
                           }});
}

} // namespace clicker::app
