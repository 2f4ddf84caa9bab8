// A researcher's preview of a cell (POST /api/researcher/preview): the
// participant cookie it sets opens the real pages in that cell, flagged,
// never counted in the cells' fill, and left out of exports unless
// `clicker export --include-preview`.
#include "server_process.hpp"
#include "study_walk.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace clicker::testing;
namespace http = boost::beast::http;

namespace {

std::size_t csv_rows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) {
        ++lines;
    }
    return lines - 1; // the header
}

} // namespace

TEST(Preview, AResearchersPreviewRunsTheChosenCellAndCountsNowhere)
{
    const auto dir = temp_dir("preview");
    const auto db_file = dir / "db.sqlite";
    {
        auto db = clicker::storage::open_database(db_file, clicker::storage::Access::read_write);
        clicker::auth::add_researcher(*db, "alice", clicker::auth::hash_password("a long enough password"), 1);
    }
    ServerProcess server(db_file, {"--study", one_block_study().string()});
    const auto signed_in = http_request(server.port(), http::verb::post, "/api/researcher/sign-in",
                                        {{"Content-Type", "application/json"}},
                                        R"({"name": "alice", "password": "a long enough password"})");
    ASSERT_EQ(signed_in.result(), http::status::ok) << signed_in.body();
    const std::vector<std::pair<std::string, std::string>> researcher{
        {"Cookie", set_cookie_pair(signed_in)},
        {"X-CSRF-Token", nlohmann::json::parse(signed_in.body())["csrf_token"].get<std::string>()}};

    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/preview", {researcher[0]}, R"({"cell": 1})")
                  .result(),
              http::status::forbidden); // no CSRF token
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/preview", researcher, R"({"cell": 7})")
                  .result(),
              http::status::bad_request);
    const auto preview = http_request(server.port(), http::verb::post, "/api/researcher/preview", researcher, R"({"cell": 1})");
    ASSERT_EQ(preview.result(), http::status::ok) << preview.body();
    const std::string cookie = set_cookie_pair(preview);
    ASSERT_EQ(cookie.rfind("clicker_participant=", 0), 0U) << cookie;

    // The real pages, flagged; consent puts them in cell 1 whatever the balance says.
    const auto flow = http_request(server.port(), http::verb::get, "/api/flow", {{"Cookie", cookie}});
    const auto view = nlohmann::json::parse(flow.body());
    EXPECT_EQ(view["researcher_preview"], true) << flow.body();
    EXPECT_EQ(view["phase"]["type"], "consent");
    const auto consent = http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie);
    ASSERT_EQ(consent.result_int(), 200U) << consent.body();
    const auto survey = http_send(server.port(), http::verb::post, "/api/phases/1", one_block_survey_answers(), cookie);
    ASSERT_EQ(survey.result_int(), 200U) << survey.body();
    EXPECT_EQ(nlohmann::json::parse(survey.body())["view"]["phase"]["type"], "training");

    // A real participant next: the fill the dashboard and balancing see has only them.
    (void)walk_to_training(server.port());
    const auto snapshot = nlohmann::json::parse(
        http_request(server.port(), http::verb::get, "/api/researcher/dashboard", researcher).body());
    int fill = 0;
    for (const auto& c : snapshot["studies"][0]["cells"]) {
        fill += c["fill"].get<int>();
    }
    EXPECT_EQ(fill, 1) << snapshot.dump();
    ASSERT_EQ(server.stop(), 0);
    {
        SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
        EXPECT_EQ(db.execAndGet("SELECT cell FROM participants WHERE preview_cell = 1").getInt(), 1);
        EXPECT_EQ(db.execAndGet("SELECT COUNT(*) FROM participants").getInt(), 2);
    }

    ASSERT_EQ(run_clicker({"export", "--db", db_file.string(), "--out", (dir / "plain").string()}).exit_code, 0);
    ASSERT_EQ(run_clicker({"export", "--db", db_file.string(), "--out", (dir / "all").string(), "--include-preview"})
                  .exit_code,
              0);
    EXPECT_EQ(csv_rows(dir / "plain" / "participants.csv"), 1U);
    EXPECT_EQ(csv_rows(dir / "all" / "participants.csv"), 2U);
    EXPECT_EQ(csv_rows(dir / "plain" / "responses.csv") * 2, csv_rows(dir / "all" / "responses.csv"));
    EXPECT_EQ(csv_rows(dir / "plain" / "tables" / "participants.csv"), 1U);
    EXPECT_EQ(csv_rows(dir / "all" / "tables" / "participants.csv"), 2U);
    EXPECT_EQ(csv_rows(dir / "plain" / "tables" / "survey_responses.csv") * 2,
              csv_rows(dir / "all" / "tables" / "survey_responses.csv"));
}
