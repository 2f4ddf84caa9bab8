#include "server/export/csv.hpp"
#include "server/export/study_export.hpp"
#include "server/storage/database.hpp"

#include "../temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

using namespace clicker;
using namespace clicker::exporting;

TEST(CsvInjection, FormulaStartsGetOneApostropheAndComeBack)
{
    for (const std::string bad : {"=1+1", "+1", "-1", "@SUM(A1)", "\tx", "\rx", "\nx", "'quoted"}) {
        const std::string cell = csv_cell(Cell{bad});
        std::vector<std::vector<std::string>> rows;
        ASSERT_TRUE(parse_csv(cell + ",x\r\n", rows)) << cell;
        EXPECT_EQ(rows.at(0).at(0), bad);
        // The first character a spreadsheet sees (after an optional quote) is the apostrophe.
        EXPECT_EQ(cell[cell[0] == '"' ? 1 : 0], '\'') << cell;
    }
    EXPECT_EQ(csv_cell(Cell{std::string("a=b")}), "a=b");
    EXPECT_EQ(csv_cell(Cell{std::string("=HYPERLINK(\"x\")")}), "\"'=HYPERLINK(\"\"x\"\")\"");
    // Numbers are not text: they stay numbers.
    EXPECT_EQ(csv_cell(Cell{std::int64_t{-5}}), "-5");
    EXPECT_EQ(csv_cell(Cell{-0.25}), "-0.25");
    // NULL and the empty text differ.
    EXPECT_EQ(csv_cell(Cell{Null{}}), "");
    EXPECT_EQ(csv_cell(Cell{std::string()}), "\"\"");
    std::vector<std::vector<ParsedField>> fields;
    ASSERT_TRUE(parse_csv_fields(",\"\"\r\n", fields));
    EXPECT_FALSE(fields[0][0].quoted);
    EXPECT_TRUE(fields[0][1].quoted);
    EXPECT_EQ(fields[0][1].text, "");
}

namespace {

// A tiny simulated study: two sessions, hostile texts, presses on some steps.
void fill(SQLite::Database& db)
{
    db.exec("INSERT INTO sessions VALUES ('s-a', 'nfs', '=room', 1, 1, 500, 10), ('s-b', 'other', 'e2', 2, 1, 2000, 20)");
    db.exec("INSERT INTO steps VALUES "
            "('s-a', 0, 'north', '{\"a\":[1,2]}', 1000, 1003), "
            "('s-a', 1, '-west', 'line\nbreak, \"q\"', 1500, 1500), "
            "('s-a', 2, 'east', '', 2000, 2010), "
            "('s-b', 0, '@pull', 'x', 5000, 5001)");
    // Step 0: reward then punish (last press counts: -1); step 2: one reward.
    db.exec("INSERT INTO feedback VALUES "
            "('s-a', 0, 0, 1, 'button', 1.5, 1200), ('s-a', 1, 0, -1, 'key', 2.25, 1300), "
            "('s-a', 2, 2, 1, 'key', 3.0, 2100)");
}

std::string read_file(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(StudyExport, StepsRoundTripExactlyWithHandComputedPresses)
{
    const auto dir = clicker::testing::fresh_temp_dir("export");
    {
        auto db = storage::open_database(dir / "db.sqlite", storage::Access::read_write);
        fill(*db);
    }
    const auto written = export_study(dir / "db.sqlite", dir / "out", std::nullopt);
    ASSERT_EQ(written.size(), export_files().size() + 1);
    std::vector<std::vector<ParsedField>> rows;
    ASSERT_TRUE(parse_csv_fields(read_file(dir / "out" / "steps.csv"), rows));
    ASSERT_EQ(rows.size(), 5u);
    const auto& header = rows[0];
    ASSERT_EQ(header.size(), export_files()[0].columns.size());
    const auto col = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i].text == name) {
                return i;
            }
        }
        ADD_FAILURE() << name;
        return std::size_t{0};
    };
    // Row 1: s-a step 0, presses +1 then -1: 1 reward, 1 punish, credited -1, first press 1200-1003.
    EXPECT_EQ(rows[1][col("session_id")].text, "s-a");
    EXPECT_EQ(rows[1][col("environment")].text, "=room");
    EXPECT_EQ(rows[1][col("state")].text, "{\"a\":[1,2]}");
    EXPECT_EQ(rows[1][col("send_lateness_us")].text, "3");
    EXPECT_EQ(rows[1][col("reward_presses")].text, "1");
    EXPECT_EQ(rows[1][col("punish_presses")].text, "1");
    EXPECT_EQ(rows[1][col("credited_feedback")].text, "-1");
    EXPECT_EQ(rows[1][col("first_press_latency_us")].text, "197");
    // Row 2: hostile text comes back exactly; no press: 0 and NULL latency.
    EXPECT_EQ(rows[2][col("action")].text, "-west");
    EXPECT_EQ(rows[2][col("state")].text, "line\nbreak, \"q\"");
    EXPECT_EQ(rows[2][col("credited_feedback")].text, "0");
    EXPECT_EQ(rows[2][col("first_press_latency_us")].text, "");
    EXPECT_FALSE(rows[2][col("first_press_latency_us")].quoted);
    // Row 3: the empty state is the empty text, not NULL.
    EXPECT_EQ(rows[3][col("state")].text, "");
    EXPECT_TRUE(rows[3][col("state")].quoted);
    EXPECT_EQ(rows[3][col("credited_feedback")].text, "1");
    EXPECT_EQ(rows[4][col("action")].text, "@pull");
    // The raw bytes never start a cell with a formula character.
    const std::string raw = read_file(dir / "out" / "steps.csv");
    EXPECT_EQ(raw.find(",=room"), std::string::npos);
    EXPECT_NE(raw.find(",'=room"), std::string::npos);

    // --study keeps one study's rows.
    const auto only = export_study(dir / "db.sqlite", dir / "only", std::string("other"));
    ASSERT_TRUE(parse_csv_fields(read_file(dir / "only" / "steps.csv"), rows));
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1][0].text, "s-b");
}

TEST(StudyExport, EveryTextCellRoundTripsAgainstTheDatabase)
{
    const auto dir = clicker::testing::fresh_temp_dir("export");
    auto db = storage::open_database(dir / "db.sqlite", storage::Access::read_write);
    fill(*db);
    std::ostringstream out;
    const ExportFile& steps = *find_export_file("steps.csv");
    EXPECT_EQ(write_export_file(*db, steps, std::nullopt, out), 4u);
    std::vector<std::vector<ParsedField>> rows;
    ASSERT_TRUE(parse_csv_fields(out.str(), rows));
    SQLite::Statement q(*db, steps.sql);
    q.bind(1);
    std::size_t r = 1;
    while (q.executeStep()) {
        for (int c = 0; c < q.getColumnCount(); ++c) {
            const auto& field = rows.at(r).at(static_cast<std::size_t>(c));
            if (q.getColumn(c).isNull()) {
                EXPECT_TRUE(field.text.empty() && !field.quoted);
            } else if (q.getColumn(c).isInteger()) {
                EXPECT_EQ(std::stoll(field.text), q.getColumn(c).getInt64());
            } else {
                EXPECT_EQ(field.text, q.getColumn(c).getString());
            }
        }
        ++r;
    }
    EXPECT_EQ(r, rows.size());
}

TEST(StudyExport, CodebookListsEveryColumnAndDataMdDocumentsIt)
{
    std::ostringstream out;
    const std::size_t n = write_codebook(out);
    std::vector<std::vector<std::string>> rows;
    ASSERT_TRUE(parse_csv(out.str(), rows));
    ASSERT_EQ(rows.size(), n + 1);
    std::set<std::pair<std::string, std::string>> listed;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 6u);
        EXPECT_TRUE(rows[i][2] == "integer" || rows[i][2] == "real" || rows[i][2] == "text" || rows[i][2] == "boolean");
        EXPECT_FALSE(rows[i][5].empty()) << rows[i][1];
        listed.insert({rows[i][0], rows[i][1]});
    }
    std::size_t expected = codebook_file().columns.size();
    for (const auto& f : export_files()) {
        expected += f.columns.size();
        for (const auto& c : f.columns) {
            EXPECT_TRUE(listed.count({f.name, c.name})) << f.name << " " << c.name;
        }
    }
    EXPECT_EQ(n, expected);
    // docs/DATA.md has a row "| `column` |" for every column, under the file's heading.
    const std::string doc = read_file(std::filesystem::path(CLICKER_SOURCE_DIR) / "docs" / "DATA.md");
    ASSERT_FALSE(doc.empty());
    const auto check_file = [&](const ExportFile& f) {
        const auto heading = doc.find("## " + f.name);
        ASSERT_NE(heading, std::string::npos) << f.name;
        const auto next = doc.find("\n## ", heading + 3);
        const std::string section = doc.substr(heading, next == std::string::npos ? std::string::npos : next - heading);
        for (const auto& c : f.columns) {
            EXPECT_NE(section.find("| `" + c.name + "` | " + std::string(type_name(c.type)) + " |"), std::string::npos)
                << f.name << " " << c.name;
        }
    };
    for (const auto& f : export_files()) {
        check_file(f);
    }
    check_file(codebook_file());
}

TEST(StudyExport, FilesWithoutTheirTablesGetOnlyTheHeader)
{
    const auto dir = clicker::testing::fresh_temp_dir("export");
    {
        SQLite::Database empty((dir / "empty.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
        empty.exec("CREATE TABLE unrelated (x INTEGER)");
    }
    const auto written = export_study(dir / "empty.sqlite", dir / "out", std::nullopt);
    ASSERT_FALSE(written.empty());
    EXPECT_EQ(written[0].rows, 0u);
    std::vector<std::vector<std::string>> rows;
    ASSERT_TRUE(parse_csv(read_file(written[0].path), rows));
    EXPECT_EQ(rows.size(), 1u);
}
