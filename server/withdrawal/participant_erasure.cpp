#include "server/withdrawal/participant_erasure.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

namespace clicker::withdrawal {

namespace {

struct TableKeys {
    bool participant_id = false;
    bool session_id = false;
    std::set<std::string> references; // tables its foreign keys point to
};

std::string quoted(const std::string& name)
{
    std::string out = "\"";
    for (const char c : name) {
        out += c;
        if (c == '"') {
            out += '"';
        }
    }
    return out + "\"";
}

// The tables that may hold a participant's rows, keyed by the schema itself.
std::map<std::string, TableKeys> data_tables(SQLite::Database& db)
{
    std::vector<std::string> names;
    SQLite::Statement tables(db, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%'");
    while (tables.executeStep()) {
        names.push_back(tables.getColumn(0).getString());
    }
    std::map<std::string, TableKeys> out;
    for (const auto& name : names) {
        TableKeys keys;
        SQLite::Statement columns(db, "SELECT name FROM pragma_table_info(?)");
        columns.bind(1, name);
        while (columns.executeStep()) {
            const std::string column = columns.getColumn(0).getString();
            keys.participant_id = keys.participant_id || column == "participant_id";
            keys.session_id = keys.session_id || column == "session_id";
        }
        if (!keys.participant_id && !keys.session_id) {
            continue;
        }
        SQLite::Statement refs(db, "SELECT \"table\" FROM pragma_foreign_key_list(?)");
        refs.bind(1, name);
        while (refs.executeStep()) {
            keys.references.insert(refs.getColumn(0).getString());
        }
        out.emplace(name, std::move(keys));
    }
    return out;
}

// Children before the tables they reference, so every DELETE keeps the
// foreign keys intact (they are enforced: storage/database.hpp).
std::vector<std::string> deletion_order(const std::map<std::string, TableKeys>& tables)
{
    std::set<std::string> left;
    for (const auto& [name, keys] : tables) {
        left.insert(name);
    }
    std::vector<std::string> order;
    while (!left.empty()) {
        const auto referenced_by_left = [&](const std::string& t) {
            return std::any_of(left.begin(), left.end(), [&](const std::string& u) {
                return u != t && tables.at(u).references.count(t) > 0;
            });
        };
        const auto next = std::find_if_not(left.begin(), left.end(), referenced_by_left);
        // A cycle cannot be ordered: take any, and let the foreign key fail loudly.
        const std::string t = next != left.end() ? *next : *left.begin();
        order.push_back(t);
        left.erase(t);
    }
    return order;
}

std::optional<Found> read_found(SQLite::Statement& q, std::string& problem, const std::string& what)
{
    std::optional<Found> found;
    int rows = 0;
    std::set<std::string> studies;
    while (q.executeStep()) {
        ++rows;
        found = Found{q.getColumn(0).getString(), q.getColumn(1).getString(), q.getColumn(2).getString(),
                      q.getColumn(3).isNull() ? -1 : q.getColumn(3).getInt()};
        studies.insert(found->study);
    }
    if (rows == 0) {
        problem = "no participant " + what + " (never taken part, or withdrawn already)";
        return std::nullopt;
    }
    if (rows > 1) {
        std::string list;
        for (const auto& s : studies) {
            list += (list.empty() ? "" : ", ") + s;
        }
        problem = what + " took part in " + std::to_string(rows) + " studies (" + list + "): name one with --study";
        return std::nullopt;
    }
    return found;
}

} // namespace

std::optional<Found> find_participant(SQLite::Database& db, const Target& target, std::string& problem)
{
    if (!db.tableExists("participants")) {
        problem = "this database has no participants";
        return std::nullopt;
    }
    if (!target.participant_id.empty()) {
        SQLite::Statement q(db, "SELECT participant_id, study, status, cell FROM participants "
                                "WHERE participant_id = ?1 AND (?2 = '' OR study = ?2)");
        q.bind(1, target.participant_id);
        q.bind(2, target.study);
        return read_found(q, problem, "with id " + target.participant_id);
    }
    SQLite::Statement q(db, "SELECT p.participant_id, p.study, p.status, p.cell FROM external_ids x "
                            "JOIN participants p ON p.participant_id = x.participant_id "
                            "WHERE x.source = ?1 AND x.external_id = ?2 AND (?3 = '' OR x.study = ?3)");
    q.bind(1, target.source);
    q.bind(2, target.external_id);
    q.bind(3, target.study);
    return read_found(q, problem, "with " + target.source + " id " + target.external_id);
}

std::size_t erase_participant(SQLite::Database& db, const Found& who, const std::string& reason,
                              const std::string& withdrawn_by, std::int64_t now_us)
{
    const auto tables = data_tables(db);
    std::vector<std::string> sessions;
    if (tables.count("training_sessions") > 0) {
        SQLite::Statement q(db, "SELECT session_id FROM training_sessions WHERE participant_id = ?");
        q.bind(1, who.participant_id);
        while (q.executeStep()) {
            sessions.push_back(q.getColumn(0).getString());
        }
    }
    std::size_t deleted = 0;
    for (const auto& name : deletion_order(tables)) {
        const TableKeys& keys = tables.at(name);
        if (keys.session_id) {
            SQLite::Statement del(db, "DELETE FROM " + quoted(name) + " WHERE session_id = ?");
            for (const auto& id : sessions) {
                del.reset();
                del.bind(1, id);
                deleted += static_cast<std::size_t>(del.exec());
            }
        }
        if (keys.participant_id) {
            SQLite::Statement del(db, "DELETE FROM " + quoted(name) + " WHERE participant_id = ?");
            del.bind(1, who.participant_id);
            deleted += static_cast<std::size_t>(del.exec());
        }
    }
    SQLite::Statement tomb(db, "INSERT INTO withdrawals (study, withdrawn_us, reason, withdrawn_by) VALUES (?, ?, ?, ?)");
    tomb.bind(1, who.study);
    tomb.bind(2, static_cast<int64_t>(now_us));
    tomb.bind(3, reason);
    tomb.bind(4, withdrawn_by);
    tomb.exec();
    return deleted;
}

} // namespace clicker::withdrawal
