// The export's general rules: CSV injection, headers on a database without
// the tables, docs/DATA.md agreeing with the codebook, and exporting while
// the Writer commits.
#include "csv_table.hpp"
#include "export_fixture.hpp"

#include "support/temp_dir.hpp"

#include "server/export/csv.hpp"
#include "server/export/study_export.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace clicker;
using namespace clicker::exporting;
using clicker::testing::CsvTable;

TEST(CsvInjection, FormulaStartsGetOneApostropheAndComeBack)
{
    for (const std::string bad : {"=1+1", "+1", "-1", "@SUM(A1)", "\tx", "\rx", "\nx", "'quoted", "=a,\"b\""}) {
        const std::string text = csv_cell(Cell{bad});
        std::vector<std::vector<std::string>> rows;
        ASSERT_TRUE(parse_csv(text + ",x\r\n", rows)) << text;
        EXPECT_EQ(rows.at(0).at(0), bad);
        // The first character a spreadsheet sees (after an optional quote) is the apostrophe.
        EXPECT_EQ(text[text[0] == '"' ? 1 : 0], '\'') << text;
    }
    EXPECT_EQ(csv_cell(Cell{std::string("a=b")}), "a=b");
    EXPECT_EQ(csv_cell(Cell{std::string("=HYPERLINK(\"x\")")}), "\"'=HYPERLINK(\"\"x\"\")\"");
    // Numbers are not text: they stay numbers.
    EXPECT_EQ(csv_cell(Cell{std::int64_t{-5}}), "-5");
    EXPECT_EQ(csv_cell(Cell{-0.25}), "-0.25");
    // NULL and the empty text differ.
    EXPECT_EQ(csv_cell(Cell{Null{}}), "");
    EXPECT_EQ(csv_cell(Cell{std::string()}), "\"\"");
}

TEST(StudyExport, FilesWithoutTheirTablesGetOnlyTheHeader)
{
    const auto dir = clicker::testing::fresh_temp_dir("export");
    {
        SQLite::Database empty((dir / "empty.sqlite").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
        empty.exec("CREATE TABLE unrelated (x INTEGER)");
    }
    const auto written = export_study(dir / "empty.sqlite", dir / "out", std::nullopt);
    ASSERT_EQ(written.size(), export_files().size());
    for (const auto& w : written) {
        const CsvTable t = CsvTable::read(w.path);
        EXPECT_FALSE(t.header.empty()) << w.name;
        if (w.name != "codebook.csv") {
            EXPECT_EQ(w.rows, 0u) << w.name;
            EXPECT_TRUE(t.rows.empty()) << w.name;
        }
    }
    std::filesystem::remove_all(dir);
}

namespace {

// A codebook text as a Markdown table cell: pipes escaped.
std::string markdown_cell(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        if (c == '|') {
            out += '\\';
        }
        out += c;
    }
    return out;
}

} // namespace

TEST(StudyExport, DataMdDocumentsEveryColumnOfTheCodebook)
{
    // docs/DATA.md has the codebook's row for every fixed column, under
    // the file's heading (participants.csv's item columns are described there
    // in general, as they depend on the study).
    const auto dir = clicker::testing::fresh_temp_dir("export");
    auto db = storage::open_database(dir / "db.sqlite", storage::Access::read_write);
    const std::string doc =
        clicker::testing::read_text(std::filesystem::path(CLICKER_SOURCE_DIR) / "docs" / "DATA.md");
    ASSERT_FALSE(doc.empty());
    for (const auto& f : export_files()) {
        const auto heading = doc.find("## " + f.name);
        ASSERT_NE(heading, std::string::npos) << f.name;
        const auto next = doc.find("\n## ", heading + 3);
        const std::string section = doc.substr(heading, next == std::string::npos ? std::string::npos : next - heading);
        for (const auto& c : f.columns(*db, ExportOptions{})) {
            // The whole row: name, type, unit, allowed values and meaning as the codebook has them.
            const std::string row = "| `" + c.name + "` | " + std::string(type_name(c.type)) + " | " +
                                    markdown_cell(c.unit) + " | " + markdown_cell(c.allowed) + " | " +
                                    markdown_cell(c.meaning) + " |";
            EXPECT_NE(section.find(row), std::string::npos) << f.name << ": DATA.md lacks the row\n" << row;
        }
    }
    std::filesystem::remove_all(dir);
}

TEST(StudyExport, RunsWhileTheWriterCommits)
{
    // The export reads one snapshot on its own read-only connection; the
    // Writer keeps committing flow events meanwhile and none of its jobs fails.
    const auto dir = clicker::testing::fresh_temp_dir("export");
    clicker::testing::write_export_fixture(dir / "db.sqlite");
    storage::Writer writer(dir / "db.sqlite", 1024);
    std::atomic<bool> stop{false};
    std::atomic<int> committed{0};
    std::atomic<int> failed{0};
    std::thread producer([&] {
        for (int i = 0; !stop.load(); ++i) {
            const bool queued = writer.submit(storage::WriteJob{
                [i](SQLite::Database& db) {
                    SQLite::Statement st(db, "INSERT INTO flow_events (participant_id, at_us, event, phase_index, "
                                             "detail) VALUES ('p-2', ?, 'resumed', 2, '{}')");
                    st.bind(1, std::int64_t{10'000'000} + i);
                    st.exec();
                },
                [&](bool ok, const std::string&) { (ok ? committed : failed)++; }});
            if (!queued) {
                std::this_thread::yield();
            }
        }
    });
    std::size_t exports = 0;
    std::size_t last_events = 7;
    while (exports < 5 || committed.load() < 50) {
        const auto w = export_study(dir / "db.sqlite", dir / ("out" + std::to_string(exports % 2)), std::nullopt);
        EXPECT_EQ(w[0].rows, 10u);
        EXPECT_GE(w[4].rows, last_events); // the events only grow
        last_events = w[4].rows;
        ++exports;
    }
    stop = true;
    producer.join();
    writer.stop();
    EXPECT_EQ(failed.load(), 0);
    EXPECT_GE(committed.load(), 50);
    std::filesystem::remove_all(dir);
}
