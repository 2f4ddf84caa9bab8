#include "simulate_test_support.hpp"
#include "support/query_int.hpp"

#include "server_process.hpp"
#include "server/simulate/paper_comparison.hpp"

#include <gtest/gtest.h>


#include <iostream>
#include <regex>

namespace clicker::testing {

void expect_complete_export(const std::filesystem::path& db_file, const std::filesystem::path& dir,
                            const std::vector<std::string>& tables, std::map<std::string, int>& analysis)
{
    const auto exported = run_clicker({"export", "--db", db_file.string(), "--out", (dir / "out").string()});
    ASSERT_EQ(exported.exit_code, 0) << exported.output;
    // "out/tables/participants.csv: 200 rows"; the analysis files (steps.csv, ...) sit outside tables/.
    std::map<std::string, int> rows;
    const std::regex line(R"(([^\s:]+\.csv): (\d+) rows)");
    for (std::sregex_iterator it(exported.output.begin(), exported.output.end(), line), end; it != end; ++it) {
        const std::filesystem::path file((*it)[1].str());
        const int n = std::stoi((*it)[2].str());
        if (file.parent_path().filename() == "tables") {
            rows[file.stem().string()] = n;
        } else {
            analysis[file.filename().string()] = n;
        }
    }
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    for (const auto& table : tables) {
        const auto it = rows.find(table);
        ASSERT_NE(it, rows.end()) << table << " was not exported:\n" << exported.output;
        EXPECT_EQ(it->second, query_int(db, "SELECT COUNT(*) FROM " + table)) << table;
        EXPECT_GT(it->second, 0) << table << " is empty";
    }
}

simulate::SimulationConfig shipped_study(const std::string& study, const std::filesystem::path& db_file,
                                        int participants, std::uint64_t seed)
{
    simulate::SimulationConfig c;
    c.study_dir = std::filesystem::path(CLICKER_SOURCE_DIR) / "studies" / study;
    c.db_file = db_file;
    c.participants = participants;
    c.seed = seed;
    c.trainers = simulate::default_trainers();
    bool found = false;
    const std::string error = simulate::apply_study_trainers(c.study_dir, c.trainers, found);
    EXPECT_EQ(error, "");
    EXPECT_TRUE(found) << study << " has no simulation.json";
    return c;
}

void expect_paper_statistics(const simulate::SimulationConfig& c, const std::string& study_name)
{
    ASSERT_FALSE(c.trainers.compare.empty());
    const auto rows = simulate::compare_with_paper(c.db_file, study_name, c.trainers.compare);
    const std::string table = simulate::format_comparison(rows);
    for (const auto& r : rows) {
        EXPECT_TRUE(r.within()) << r.measure << " (" << r.source << ")\n" << table;
    }
    std::cout << table;
}

} // namespace clicker::testing
