// What the participant page needs from a real `clicker serve` besides the
// flow: error answers that carry the study's wording, the strict CSP on the
// page (this study does not use MTurk, so forms stay on our origin), and the
// study-file route that never serves the study's own files.
#include "server_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::testing;
namespace beast = boost::beast;
namespace http = beast::http;
using nlohmann::json;

namespace {

http::response<http::string_body> post(unsigned short port, const std::string& target, const std::string& body)
{
    boost::asio::io_context ioc;
    boost::asio::ip::tcp::socket socket(ioc);
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
    http::request<http::string_body> req{http::verb::post, target, 11};
    req.set(http::field::host, "127.0.0.1");
    req.set(http::field::content_type, "application/json");
    req.body() = body;
    req.prepare_payload();
    http::write(socket, req);
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(socket, buffer, res);
    return res;
}

} // namespace

TEST(PageSupport, ErrorAnswersCarryTheStudysWording)
{
    const auto dir = temp_dir("page-support");
    ServerProcess server(dir / "db.sqlite");
    // An empty PROLIFIC_PID is refused.
    const auto refused = post(server.port(), "/api/participants", R"({"query":"PROLIFIC_PID=&STUDY_ID=s"})");
    ASSERT_EQ(refused.result_int(), 400) << refused.body();
    const json body = json::parse(refused.body());
    EXPECT_TRUE(body.contains("error"));
    EXPECT_FALSE(body["study"]["title"].get<std::string>().empty());
    EXPECT_TRUE(body["strings"]["retry"].is_string());

    const auto lost = http_get(server.port(), "/api/flow");
    ASSERT_EQ(lost.result_int(), 401);
    EXPECT_TRUE(json::parse(lost.body())["strings"]["continue"].is_string());
}

TEST(PageSupport, ThePageHasTheStrictPolicyAndStudyFilesAreImagesOnly)
{
    const auto dir = temp_dir("page-support");
    ServerProcess server(dir / "db.sqlite");
    const auto page = http_get(server.port(), "/");
    ASSERT_EQ(page.result_int(), 200);
    const std::string csp(page["Content-Security-Policy"]);
    EXPECT_NE(csp.find("form-action 'self';"), std::string::npos) << csp;
    EXPECT_EQ(csp.find("mturk"), std::string::npos) << csp;
    EXPECT_NE(page.body().find("js/main.js"), std::string::npos);

    EXPECT_EQ(http_get(server.port(), "/study/study.json").result_int(), 404);
    EXPECT_EQ(http_get(server.port(), "/study/texts/consent.md").result_int(), 404);
    EXPECT_EQ(http_get(server.port(), "/study/environments.json").result_int(), 404);
    EXPECT_EQ(http_get(server.port(), "/study/%2e%2e/need-for-speed/study.json").result_int(), 404);
    EXPECT_EQ(http_get(server.port(), "/study/a%5cb.png").result_int(), 400);
}
