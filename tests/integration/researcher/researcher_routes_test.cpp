// The researcher area over the wire: a real `clicker serve`, a real SQLite
// file with the researcher tables, raw HTTP requests.
#include "server_process.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/export/csv.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <nlohmann/json.hpp>
#include <SQLiteCpp/Statement.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace http = boost::beast::http;
using namespace clicker;
using clicker::testing::ServerProcess;

namespace {

using clicker::testing::http_request;
using clicker::testing::set_cookie_pair;

// A database with every listed migration plus the researcher tables, and
// one account: alice / "a long enough password".
std::filesystem::path prepared_db(const std::filesystem::path& dir)
{
    const auto file = dir / "db.sqlite";
    auto db = storage::open_database(file, storage::Access::read_write);
    if (!db->tableExists("researchers")) {
        std::ifstream in(std::filesystem::path(CLICKER_SOURCE_DIR) / "migrations" / "0004_researchers.sql");
        std::stringstream sql;
        sql << in.rdbuf();
        db->exec(sql.str());
    }
    auth::add_researcher(*db, "alice", auth::hash_password("a long enough password"), 1);
    return file;
}

const std::vector<std::pair<http::verb, std::string>> guarded_routes{
    {http::verb::get, "/api/researcher/session"},
    {http::verb::get, "/api/researcher/health"},
    {http::verb::get, "/api/researcher/dashboard"},
    {http::verb::get, "/api/researcher/export/steps.csv"},
    {http::verb::get, "/api/researcher/export/codebook.csv"},
    {http::verb::get, "/api/researcher/export/nothing.csv"},
    {http::verb::get, "/api/researcher/anything"},
    {http::verb::post, "/api/researcher/sign-out"},
    {http::verb::post, "/api/researcher/anything"},
    {http::verb::get, "/researcher/"},
    {http::verb::get, "/researcher/index.html"},
    {http::verb::get, "/researcher/dashboard.js"},
};

} // namespace

TEST(ResearcherRoutes, EveryRouteRefusesWithoutASession)
{
    const auto dir = clicker::testing::temp_dir("researcher");
    ServerProcess server(prepared_db(dir));
    for (const auto& [verb, target] : guarded_routes) {
        for (const std::string& cookie : {std::string(), "clicker_researcher=" + std::string(64, 'a'), std::string("clicker_researcher=junk")}) {
            std::vector<std::pair<std::string, std::string>> headers;
            if (!cookie.empty()) {
                headers.emplace_back("Cookie", cookie);
            }
            const auto res = http_request(server.port(), verb, target, headers);
            EXPECT_TRUE(res.result() == http::status::unauthorized || res.result() == http::status::forbidden)
                << target << " with '" << cookie << "' answered " << res.result_int();
            EXPECT_EQ(res.body().find("session_id"), std::string::npos);
        }
    }
    // Other spellings of the area's path never reach its files through the static fallback.
    for (const std::string target : {"/%72esearcher/index.html", "//researcher/index.html", "/./researcher/index.html"}) {
        const auto res = http_request(server.port(), http::verb::get, target);
        EXPECT_NE(res.result(), http::status::ok) << target;
    }
}

TEST(ResearcherRoutes, SignInCookieCsrfAndSignOut)
{
    const auto dir = clicker::testing::temp_dir("researcher");
    ServerProcess server(prepared_db(dir));
    const std::vector<std::pair<std::string, std::string>> json{{"Content-Type", "application/json"}};
    auto wrong = http_request(server.port(), http::verb::post, "/api/researcher/sign-in", json,
                         R"({"name":"alice","password":"wrong password!"})");
    EXPECT_EQ(wrong.result(), http::status::unauthorized);
    EXPECT_TRUE(wrong[http::field::set_cookie].empty());

    auto ok = http_request(server.port(), http::verb::post, "/api/researcher/sign-in", json,
                      R"({"name":"alice","password":"a long enough password"})");
    ASSERT_EQ(ok.result(), http::status::ok) << ok.body();
    const std::string set(ok[http::field::set_cookie]);
    EXPECT_NE(set.find("HttpOnly"), std::string::npos);
    EXPECT_NE(set.find("SameSite=Strict"), std::string::npos);
    EXPECT_EQ(set.find("Secure"), std::string::npos); // plain HTTP here
    const auto body = nlohmann::json::parse(ok.body());
    const std::string csrf = body.at("csrf_token");
    const std::string cookie = set_cookie_pair(ok);

    const auto dash = http_request(server.port(), http::verb::get, "/api/researcher/dashboard", {{"Cookie", cookie}});
    ASSERT_EQ(dash.result(), http::status::ok) << dash.body();
    EXPECT_TRUE(nlohmann::json::parse(dash.body()).contains("studies"));
    // The dashboard page for a signed-in researcher; the sign-in page (status 401) for anyone else.
    const auto page = http_request(server.port(), http::verb::get, "/researcher/", {{"Cookie", cookie}});
    EXPECT_EQ(page.result(), http::status::ok);
    EXPECT_NE(page.body().find("dashboard.js"), std::string::npos);
    const auto anonymous = http_request(server.port(), http::verb::get, "/researcher/");
    EXPECT_EQ(anonymous.result(), http::status::unauthorized);
    EXPECT_NE(anonymous.body().find("sign-in-form"), std::string::npos);
    EXPECT_EQ(anonymous.body().find("dashboard.js"), std::string::npos);
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/researcher/sign_in.js").result(), http::status::ok);
    // The plotting library from our own origin (scripts/setup.sh runs npm ci in web/).
    const auto uplot = http_request(server.port(), http::verb::get, "/vendor/uPlot.esm.js");
    EXPECT_EQ(uplot.result(), http::status::ok);
    EXPECT_NE(std::string(uplot[http::field::content_type]).find("javascript"), std::string::npos);
    EXPECT_NE(http_request(server.port(), http::verb::get, "/vendor/../package.json").result(), http::status::ok);

    const auto codebook = http_request(server.port(), http::verb::get, "/api/researcher/export/codebook.csv", {{"Cookie", cookie}});
    ASSERT_EQ(codebook.result(), http::status::ok);
    std::vector<std::vector<std::string>> rows;
    ASSERT_TRUE(exporting::parse_csv(codebook.body(), rows));
    EXPECT_GT(rows.size(), 10u);
    EXPECT_NE(std::string(codebook[http::field::content_disposition]).find("codebook.csv"), std::string::npos);

    // Sign-out without, then with a wrong, then from another origin with the right CSRF token: 403.
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/sign-out", {{"Cookie", cookie}}).result(),
              http::status::forbidden);
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/sign-out",
                      {{"Cookie", cookie}, {"X-CSRF-Token", std::string(64, '0')}})
                  .result(),
              http::status::forbidden);
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/sign-out",
                      {{"Cookie", cookie}, {"X-CSRF-Token", csrf}, {"Origin", "https://evil.example"}})
                  .result(),
              http::status::forbidden);
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/session", {{"Cookie", cookie}}).result(),
              http::status::ok);
    const auto out = http_request(server.port(), http::verb::post, "/api/researcher/sign-out",
                             {{"Cookie", cookie}, {"X-CSRF-Token", csrf}});
    EXPECT_EQ(out.result(), http::status::ok);
    EXPECT_EQ(http_request(server.port(), http::verb::get, "/api/researcher/session", {{"Cookie", cookie}}).result(),
              http::status::unauthorized);
}

TEST(ResearcherRoutes, SignInIsLimitedToThreeAttemptsPerMinuteAndFailuresAreRecorded)
{
    const auto dir = clicker::testing::temp_dir("researcher");
    const auto db_file = prepared_db(dir);
    ServerProcess server(db_file);
    const std::vector<std::pair<std::string, std::string>> json{{"Content-Type", "application/json"}};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/sign-in", json,
                          R"({"name":"alice","password":"guess number )" + std::to_string(i) + "\"}")
                      .result(),
                  http::status::unauthorized);
    }
    // The fourth attempt is refused, even with the right password.
    const auto limited = http_request(server.port(), http::verb::post, "/api/researcher/sign-in", json,
                                 R"({"name":"alice","password":"a long enough password"})");
    EXPECT_EQ(limited.result(), http::status::too_many_requests);
    EXPECT_TRUE(limited[http::field::set_cookie].empty());
    // Another name from the same address still may try.
    EXPECT_EQ(http_request(server.port(), http::verb::post, "/api/researcher/sign-in", json,
                      R"({"name":"bob","password":"whatever it is"})")
                  .result(),
              http::status::unauthorized);
    server.stop();
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    SQLite::Statement q(db, "SELECT outcome, COUNT(*) FROM researcher_sign_ins GROUP BY outcome ORDER BY outcome");
    std::map<std::string, int> counts;
    while (q.executeStep()) {
        counts[q.getColumn(0).getString()] = q.getColumn(1).getInt();
    }
    EXPECT_EQ(counts["wrong_password"], 3);
    EXPECT_EQ(counts["unknown_user"], 1);
    EXPECT_EQ(counts.count("signed_in"), 0u);
    // The refused attempt is counted, not written: one summary row for the window.
    EXPECT_EQ(counts.count("rate_limited"), 0u);
    EXPECT_EQ(db.execAndGet("SELECT SUM(refused) FROM researcher_sign_in_refusals").getInt(), 1);
}

TEST(ResearcherRoutes, AdminAddUserReadsThePasswordFromStdin)
{
    const auto dir = clicker::testing::temp_dir("researcher");
    const auto db_file = prepared_db(dir);
    const std::string cmd = "printf 'another good password\\n' | " + std::string(CLICKER_BINARY) +
                            " admin add-user carol --db " + db_file.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string again = "printf 'another good password\\n' | " + std::string(CLICKER_BINARY) +
                              " admin add-user carol --db " + db_file.string() + " > /dev/null 2>&1";
    EXPECT_NE(std::system(again.c_str()), 0); // the name is taken
    const std::string short_pw = "printf 'short\\n' | " + std::string(CLICKER_BINARY) + " admin add-user dave --db " +
                                 db_file.string() + " > /dev/null 2>&1";
    EXPECT_NE(std::system(short_pw.c_str()), 0);
    SQLite::Database db(db_file.string(), SQLite::OPEN_READONLY);
    const auto hash = auth::password_hash_of(db, "carol");
    ASSERT_TRUE(hash);
    EXPECT_TRUE(auth::verify_password("another good password", *hash));
    EXPECT_FALSE(auth::password_hash_of(db, "dave"));
}
