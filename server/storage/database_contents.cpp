#include "server/storage/database_contents.hpp"

#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <ctime>
#include <sstream>

namespace clicker::storage {

namespace {

std::string utc_time(std::int64_t us)
{
    const std::time_t seconds = static_cast<std::time_t>(us / 1000000);
    std::tm tm{};
    gmtime_r(&seconds, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
    return text;
}

} // namespace

std::int64_t StudyParticipants::total() const
{
    std::int64_t n = 0;
    for (const auto& [status, count] : by_status) {
        n += count;
    }
    return n;
}

DatabaseContents read_contents(const std::filesystem::path& file)
{
    const auto db = open_database(file, Access::read_only);
    try {
        DatabaseContents out;
        out.schema_version = db->execAndGet("PRAGMA user_version").getInt();
        SQLite::Statement tables(*db,
                                 "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
                                 "ORDER BY name");
        while (tables.executeStep()) {
            const std::string name = tables.getColumn(0).getString();
            // The name comes from the schema itself; quoted as an identifier.
            std::string quoted = "\"";
            for (const char c : name) {
                quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
            }
            quoted += '"';
            out.tables.emplace_back(name, db->execAndGet("SELECT COUNT(*) FROM " + quoted).getInt64());
        }
        if (db->tableExists("participants")) {
            SQLite::Statement rows(*db, "SELECT study, status, COUNT(*) FROM participants GROUP BY study, status "
                                        "ORDER BY study, status");
            while (rows.executeStep()) {
                const std::string study = rows.getColumn(0).getString();
                if (out.studies.empty() || out.studies.back().study != study) {
                    out.studies.push_back({study, {}});
                }
                out.studies.back().by_status[rows.getColumn(1).getString()] = rows.getColumn(2).getInt64();
            }
            const auto last = db->execAndGet("SELECT MAX(last_active_us) FROM participants");
            if (!last.isNull()) {
                out.last_activity_us = last.getInt64();
            }
        }
        return out;
    } catch (const SQLite::Exception& e) {
        throw std::runtime_error("cannot read " + file.string() + ": " + e.what());
    }
}

std::string describe(const DatabaseContents& contents)
{
    std::ostringstream out;
    if (contents.studies.empty()) {
        out << "  participants: none\n";
    }
    for (const auto& s : contents.studies) {
        out << "  study " << s.study << ": " << s.total() << " participants (";
        bool first = true;
        for (const auto& [status, count] : s.by_status) {
            out << (first ? "" : ", ") << count << " " << status;
            first = false;
        }
        out << ")\n";
    }
    if (contents.last_activity_us) {
        out << "  last participant activity: " << utc_time(*contents.last_activity_us) << "\n";
    }
    out << "  rows:";
    std::size_t column = 8;
    for (std::size_t i = 0; i < contents.tables.size(); ++i) {
        const std::string item = " " + contents.tables[i].first + " " + std::to_string(contents.tables[i].second) +
                                 (i + 1 < contents.tables.size() ? "," : "");
        if (column + item.size() > 100) {
            out << "\n       ";
            column = 7;
        }
        out << item;
        column += item.size();
    }
    out << "\n";
    return out.str();
}

} // namespace clicker::storage
