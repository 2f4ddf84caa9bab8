// Withdrawal and unlinking as a researcher does them (docs/OPERATIONS.md,
// "Withdrawal and unlinking"): `clicker admin` through a running server
// while the participant trains, and offline on the file, where the exports
// afterwards are the exports before without the participant's lines.
#include "quick_study.hpp"
#include "server_process.hpp"
#include "study_walk.hpp"
#include "support/rows_mentioning.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <thread>

using namespace clicker::testing;
using namespace std::chrono_literals;

namespace {

constexpr const char* alice_password = "a long enough password";

void add_alice(const std::filesystem::path& db_file)
{
    auto db = clicker::storage::open_database(db_file, clicker::storage::Access::read_write);
    clicker::auth::add_researcher(*db, "alice", clicker::auth::hash_password(alice_password), 1);
}

std::vector<std::string> column_of(const std::filesystem::path& db_file, const std::string& sql)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    SQLite::Statement q(db, sql);
    std::vector<std::string> out;
    while (q.executeStep()) {
        out.push_back(q.getColumn(0).getString());
    }
    return out;
}

// Rows, in any table, with `needle` in any column.
long long rows_mentioning(const std::filesystem::path& db_file, const std::string& needle)
{
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    return rows_mentioning_anywhere(db, needle);
}

CommandResult admin(const std::vector<std::string>& args, const std::string& input = "")
{
    std::vector<std::string> argv{clicker_binary(), "admin"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_program(argv, input);
}

std::multiset<std::string> lines_of(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::multiset<std::string> out;
    for (std::string line; std::getline(in, line);) {
        out.insert(line);
    }
    return out;
}

} // namespace

TEST(Withdrawal, AParticipantMidBlockIsWithdrawnThroughTheServerAndNoRowOfTheirsRemains)
{
    const auto dir = temp_dir("withdraw-live");
    const auto db = dir / "db.sqlite";
    add_alice(db);
    ServerProcess server(db, {"--study", one_block_study_at(dir, 300).string()});
    const std::string leaving_cookie = walk_to_training(server.port());
    const std::string staying_cookie = walk_to_training(server.port());
    boost::asio::io_context ioc_leaving;
    boost::asio::io_context ioc_staying;
    WsClient leaving(ioc_leaving, server.port(), leaving_cookie);
    WsClient staying(ioc_staying, server.port(), staying_cookie);
    for (int i = 0; i < 3; ++i) {
        ASSERT_FALSE(leaving.read_until_type("step", 10s).empty());
    }
    ASSERT_FALSE(staying.read_until_type("step", 10s).empty());
    const auto ids = column_of(db, "SELECT participant_id FROM participants ORDER BY created_us");
    ASSERT_EQ(ids.size(), 2U);
    const std::string gone = ids[0];
    const std::string kept = ids[1];
    const auto sessions = column_of(db, "SELECT session_id FROM training_sessions WHERE participant_id = '" + gone + "'");
    ASSERT_EQ(sessions.size(), 1U);
    ASSERT_GT(rows_mentioning(db, sessions[0]), 1); // its session row and stored steps

    // The server holds the database, so the command signs in and goes through it.
    const auto done = admin({"withdraw", "--db", db.string(), "--participant", gone, "--user", "alice", "--reason",
                             "asked by message"},
                            std::string(alice_password) + "\n");
    ASSERT_EQ(done.exit_code, 0) << done.output;
    EXPECT_NE(done.output.find("participant " + gone + " withdrawn from need-for-speed"), std::string::npos)
        << done.output;

    // The page's socket is closed with the withdrawal's code; the other trains on.
    boost::beast::error_code ec;
    for (int i = 0; i < 20 && !ec; ++i) {
        (void)leaving.read(5s, ec);
    }
    EXPECT_EQ(ec, boost::beast::websocket::error::closed) << ec.message();
    EXPECT_EQ(leaving.stream().reason().code, 4004);
    for (int i = 0; i < 3; ++i) {
        EXPECT_FALSE(staying.read_until_type("step", 10s).empty());
    }
    // A new connection with the old cookie finds no training.
    boost::asio::io_context ioc_again;
    WsClient again(ioc_again, server.port(), leaving_cookie);
    (void)again.read(5s, ec);
    EXPECT_EQ(again.stream().reason().code, 4001);
    const auto health = nlohmann::json::parse(http_get(server.port(), "/healthz").body());
    EXPECT_EQ(health["status"], "ok") << health.dump();

    // Withdrawn already.
    const auto twice = admin({"withdraw", "--db", db.string(), "--participant", gone, "--user", "alice"},
                             std::string(alice_password) + "\n");
    EXPECT_EQ(twice.exit_code, 1) << twice.output;
    EXPECT_NE(twice.output.find("404"), std::string::npos) << twice.output;
    ASSERT_EQ(server.stop(), 0);

    EXPECT_EQ(rows_mentioning(db, gone), 0);
    EXPECT_EQ(rows_mentioning(db, sessions[0]), 0);
    EXPECT_GT(rows_mentioning(db, kept), 3);
    EXPECT_EQ(column_of(db, "SELECT reason || ' / ' || withdrawn_by FROM withdrawals"),
              std::vector<std::string>{"asked by message / alice"});
}

TEST(Withdrawal, OfflineTheExportsAreThoseBeforeWithoutTheParticipantAndUnlinkingEmptiesThePayments)
{
    const auto dir = temp_dir("withdraw-offline");
    const auto db = dir / "db.sqlite";
    const auto study = quick_study(dir);
    const auto simulated = run_clicker({"simulate", "--study", study.string(), "--db", db.string(),
                                        "--participants", "6", "--seed", "4", "--trainers",
                                        quick_trainers(dir, 20).string(), "--quiet"});
    ASSERT_EQ(simulated.exit_code, 0) << simulated.output;
    ASSERT_EQ(run_clicker({"export", "--db", db.string(), "--out", (dir / "before").string()}).exit_code, 0);

    const auto panel = column_of(db, "SELECT external_id || ' ' || participant_id FROM external_ids ORDER BY external_id");
    ASSERT_EQ(panel.size(), 6U);
    const std::string pid = panel[2].substr(0, panel[2].find(' '));
    const std::string gone = panel[2].substr(panel[2].find(' ') + 1);
    auto needles = column_of(db, "SELECT session_id FROM training_sessions WHERE participant_id = '" + gone + "'");
    ASSERT_FALSE(needles.empty());
    needles.push_back(gone);
    needles.push_back(pid);

    const auto done = admin({"withdraw", "--db", db.string(), "--external-id", pid});
    ASSERT_EQ(done.exit_code, 0) << done.output;
    EXPECT_EQ(rows_mentioning(db, gone), 0);
    ASSERT_EQ(run_clicker({"export", "--db", db.string(), "--out", (dir / "after").string()}).exit_code, 0);
    for (const char* file : {"steps.csv", "blocks.csv", "participants.csv", "responses.csv", "events.csv", "payments.csv"}) {
        auto expected = lines_of(dir / "before" / file);
        std::size_t removed = 0;
        for (auto it = expected.begin(); it != expected.end();) {
            const bool theirs = std::any_of(needles.begin(), needles.end(),
                                            [&](const std::string& n) { return it->find(n) != std::string::npos; });
            it = theirs ? (++removed, expected.erase(it)) : std::next(it);
        }
        EXPECT_GT(removed, 0U) << file;
        EXPECT_EQ(lines_of(dir / "after" / file), expected) << file;
    }
    std::ifstream codebook(dir / "after" / "codebook.csv");
    const std::string text((std::istreambuf_iterator<char>(codebook)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("1 participant withdrew"), std::string::npos);

    const auto twice = admin({"withdraw", "--db", db.string(), "--external-id", pid});
    EXPECT_EQ(twice.exit_code, 1);
    EXPECT_NE(twice.output.find("withdrawn already"), std::string::npos) << twice.output;

    // Every participation has finished: the panel ids go, the data stay.
    const auto steps_before = column_of(db, "SELECT COUNT(*) FROM training_steps");
    const auto unlinked = admin({"unlink-ids", "--db", db.string(), "--study", "need-for-speed"});
    ASSERT_EQ(unlinked.exit_code, 0) << unlinked.output;
    EXPECT_NE(unlinked.output.find("5 panel ids removed"), std::string::npos) << unlinked.output;
    EXPECT_EQ(column_of(db, "SELECT COUNT(*) FROM training_steps"), steps_before);
    ASSERT_EQ(run_clicker({"export", "--db", db.string(), "--out", (dir / "unlinked").string()}).exit_code, 0);
    EXPECT_EQ(lines_of(dir / "unlinked" / "payments.csv").size(), 1U); // the header only

    // Someone who has not finished yet: refused unless forced.
    {
        ServerProcess server(db, {"--study", study.string()});
        const auto start = http_send(server.port(), boost::beast::http::verb::post, "/api/participants",
                                     R"({"query": "PROLIFIC_PID=still-here&STUDY_ID=s&SESSION_ID=x"})");
        ASSERT_EQ(start.result_int(), 200) << start.body();
    }
    const auto refused = admin({"unlink-ids", "--db", db.string(), "--study", "need-for-speed"});
    EXPECT_EQ(refused.exit_code, 3) << refused.output;
    EXPECT_NE(refused.output.find("1 of these participations have not finished"), std::string::npos) << refused.output;
    const auto forced = admin({"unlink-ids", "--db", db.string(), "--study", "need-for-speed", "--force"});
    EXPECT_EQ(forced.exit_code, 0) << forced.output;
    EXPECT_EQ(column_of(db, "SELECT COUNT(*) FROM external_ids"), std::vector<std::string>{"0"});
}
