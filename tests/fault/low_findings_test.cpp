// Finding 8, the low findings, each against a real serve: the client's
// `attempt` (1e30 became -2147483648, "x" gave 500); "other" free text
// stored for items without an "other" option; `rendered` rows accepted for
// steps never sent; /ws upgrades from another site's page; /healthz telling
// strangers the version and counters; hidden formula starts in CSV cells
// (fullwidth ＝, a leading space, a zero-width space, U+202E); the colour
// plates' answers sent to the page.
#include "fault_support.hpp"
#include "support/query_int.hpp"
#include "study_walk.hpp"

#include "server/phases/plate_reader.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

using namespace clicker::testing;
using namespace std::chrono_literals;
namespace http = boost::beast::http;
using nlohmann::json;

namespace {

std::string start_direct(unsigned short port)
{
    const auto start = http_send(port, http::verb::post, "/api/participants", R"({"query":""})");
    EXPECT_EQ(start.result_int(), 200U) << start.body();
    return set_cookie_pair(start);
}

} // namespace

TEST(LowFindings, AnAttemptThatIsNotTheShownOneIsRefused)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = start_direct(server.port());
    for (const char* attempt : {"1e30", "\"x\"", "-1", "1", "2147483648", "0.5", "null", "[0]"}) {
        const auto res = http_send(server.port(), http::verb::post, "/api/phases/0",
                                   std::string(R"({"agree":true,"attempt":)") + attempt + "}", cookie);
        EXPECT_EQ(res.result_int(), 422U) << attempt << ": " << res.body();
    }
    const auto ok = http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true,"attempt":0})", cookie);
    EXPECT_EQ(ok.result_int(), 200U) << ok.body();
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM phase_results WHERE attempt = 0"), 1);
}

TEST(LowFindings, OtherTextIsKeptOnlyWhereTheItemOffersOtherAndItWasChosen)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = start_direct(server.port());
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie).result_int(), 200U);
    // gender offers "other" but "woman" was chosen; dog_ownership offers none.
    json body = json::parse(one_block_survey_answers());
    body["other"] = {{"gender", "typed, then another answer chosen"}, {"dog_ownership", "no such option"}};
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/1", body.dump(), cookie).result_int(), 200U);
    // A second participant chooses "other" for gender and describes it.
    const std::string second = start_direct(server.port());
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", second).result_int(), 200U);
    body["answers"]["gender"] = "other";
    body["other"] = {{"gender", "self-described"}};
    ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/1", body.dump(), second).result_int(), 200U);
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM survey_responses WHERE other_text IS NOT NULL"), 1);
    EXPECT_EQ(db.execAndGet("SELECT other_text FROM survey_responses WHERE other_text IS NOT NULL").getString(),
              "self-described");
}

TEST(LowFindings, ARenderedReportForAStepNeverSentIsRefused)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = walk_to_training(server.port());
    boost::asio::io_context ioc;
    WsClient client(ioc, server.port(), cookie);
    const std::string step = client.read_until_type("step", 20s);
    ASSERT_FALSE(step.empty());
    const auto index = json::parse(step)["index"].get<std::int64_t>();
    client.send(json{{"v", 1}, {"type", "rendered"}, {"step", index + 1000}, {"t", 5.0}, {"drawn", 6.0}}.dump());
    const std::string error = client.read_until_type("error", 10s);
    EXPECT_NE(error.find("never sent"), std::string::npos) << error;
    client.send(json{{"v", 1}, {"type", "rendered"}, {"step", index}, {"t", 5.0}, {"drawn", 6.0}}.dump());
    std::this_thread::sleep_for(300ms);
    EXPECT_EQ(server.stop(), 0);
    SQLite::Database db(server.db_file().string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders WHERE step_index = " + std::to_string(index + 1000)), 0);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM training_renders WHERE step_index = " + std::to_string(index)), 1);
}

TEST(LowFindings, AWebSocketUpgradeFromAnotherSitesPageIsRefused)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::string cookie = walk_to_training(server.port());
    const auto upgrade = [&](const std::string& origin) {
        boost::asio::io_context ioc;
        WebSocket ws(ioc);
        ws.next_layer().connect({boost::asio::ip::make_address("127.0.0.1"), server.port()});
        ws.set_option(boost::beast::websocket::stream_base::decorator([&](boost::beast::websocket::request_type& req) {
            req.set(http::field::cookie, cookie);
            req.set(http::field::origin, origin);
        }));
        boost::beast::websocket::response_type res;
        boost::beast::error_code ec;
        ws.handshake(res, "127.0.0.1", "/ws", ec);
        return res.result_int();
    };
    EXPECT_EQ(upgrade("https://evil.example"), 403U);
    EXPECT_EQ(upgrade("http://127.0.0.1.evil.example"), 403U);
    EXPECT_EQ(upgrade("http://127.0.0.1"), 101U); // the page's own origin
}

TEST(LowFindings, HealthzTellsStrangersOnlyTheStatusAndResearchersEverything)
{
    const auto dir = temp_dir("fault-low");
    const auto file = dir / "db.sqlite";
    clicker::fault::add_researcher(file, "alice", "a long enough password");
    ServerProcess server(file);
    const auto public_health = http_get(server.port(), "/healthz");
    EXPECT_EQ(public_health.result_int(), 200U);
    EXPECT_EQ(json::parse(public_health.body()), json({{"status", "ok"}}));
    EXPECT_EQ(http_get(server.port(), "/api/researcher/health").result_int(), 401U);
    const auto signed_in = http_send(server.port(), http::verb::post, "/api/researcher/sign-in",
                                     R"({"name":"alice","password":"a long enough password"})");
    ASSERT_EQ(signed_in.result_int(), 200U) << signed_in.body();
    const auto full = http_send(server.port(), http::verb::get, "/api/researcher/health", "", set_cookie_pair(signed_in));
    ASSERT_EQ(full.result_int(), 200U) << full.body();
    const json report = json::parse(full.body());
    EXPECT_EQ(report["version"], CLICKER_VERSION);
    EXPECT_EQ(report["db"]["status"], "ok");
    EXPECT_EQ(report["training"]["step_lateness"]["buckets"].size(), 10U);
    EXPECT_TRUE(report["connection_limits"]["max"].is_number_integer());
}

TEST(LowFindings, TheFlowViewCarriesNoColourPlateAnswers)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite"); // need-for-speed: consent, then the colour plates
    const std::string cookie = start_direct(server.port());
    const auto consent = http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie);
    ASSERT_EQ(consent.result_int(), 200U) << consent.body();
    const auto view = http_send(server.port(), http::verb::get, "/api/flow", "", cookie);
    const json phase = json::parse(view.body())["phase"];
    ASSERT_EQ(phase["type"], "colour_vision");
    json answers = json::object();
    for (const auto& plate : phase["params"]["plates"]["plates"]) {
        for (const char* key : {"digit", "answer", "layout_seed", "figure", "ground", "palette"}) {
            EXPECT_FALSE(plate.contains(key)) << key;
        }
        // Still a plate a person with normal colour vision reads.
        const auto seen = clicker::phases::read_plate(plate);
        ASSERT_TRUE(seen.has_value());
        answers[plate["id"].get<std::string>()] = std::to_string(*seen);
    }
    for (const auto& swatch : phase["params"]["plates"]["swatches"]) {
        EXPECT_FALSE(swatch.contains("answer"));
        for (const auto& c : phase["params"]["task_colours"]) {
            if (c["rgb"] == swatch["rgb"]) {
                answers[swatch["id"].get<std::string>()] = c["value"];
            }
        }
    }
    const auto submitted = http_send(server.port(), http::verb::post, "/api/phases/1",
                                     json{{"answers", answers}}.dump(), cookie);
    ASSERT_EQ(submitted.result_int(), 200U) << submitted.body();
    EXPECT_EQ(json::parse(submitted.body())["outcome"], "next"); // read from the dots alone, and passed
}

TEST(LowFindings, HiddenFormulaStartsAreNeutralisedInTheExport)
{
    const auto dir = temp_dir("fault-low");
    ServerProcess server(dir / "db.sqlite", {"--study", one_block_study().string()});
    const std::vector<std::string> hostile{"\xEF\xBC\x9D" "1+1",              // fullwidth ＝
                                           " =1+1",                           // a leading space
                                           "\xE2\x80\x8B" "=1+1",              // zero-width space
                                           "\xE2\x80\xAE" "=1+1"};             // U+202E
    for (const auto& text : hostile) {
        const std::string cookie = start_direct(server.port());
        ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/0", R"({"agree":true})", cookie).result_int(),
                  200U);
        json body = json::parse(one_block_survey_answers());
        body["answers"]["gender"] = "other";
        body["other"] = {{"gender", text}};
        ASSERT_EQ(http_send(server.port(), http::verb::post, "/api/phases/1", body.dump(), cookie).result_int(), 200U);
    }
    EXPECT_EQ(server.stop(), 0);
    const auto out = dir / "export";
    const auto run = run_clicker({"export", "--db", server.db_file().string(), "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::ifstream in(out / "responses.csv");
    std::stringstream csv;
    csv << in.rdbuf();
    for (const auto& text : hostile) {
        EXPECT_NE(csv.str().find("'" + text), std::string::npos) << "not neutralised: " << text;
    }
}
