#include "server_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace clicker::testing;
namespace http = boost::beast::http;

class Http : public ::testing::Test {
protected:
    static void SetUpTestSuite() { server_ = new ServerProcess(temp_dir("http") / "db.sqlite"); }
    static void TearDownTestSuite()
    {
        delete server_;
        server_ = nullptr;
    }
    static ServerProcess* server_;
};
ServerProcess* Http::server_ = nullptr;

TEST_F(Http, HealthzReportsTheStatusOnly)
{
    // The version, the writer and the counters are for signed-in researchers
    // (/api/researcher/health; tests/fault/low_findings_test.cpp).
    const auto res = http_get(server_->port(), "/healthz");
    EXPECT_EQ(res.result(), http::status::ok);
    EXPECT_EQ(res[http::field::content_type], "application/json");
    EXPECT_EQ(nlohmann::json::parse(res.body()), nlohmann::json({{"status", "ok"}}));
}

TEST_F(Http, ServesThePageWithSecurityHeaders)
{
    const auto res = http_get(server_->port(), "/");
    EXPECT_EQ(res.result(), http::status::ok);
    EXPECT_EQ(res[http::field::content_type], "text/html; charset=utf-8");
    EXPECT_EQ(res["X-Content-Type-Options"], "nosniff");
    EXPECT_NE(std::string(res["Content-Security-Policy"]).find("default-src 'self'"), std::string::npos);
    EXPECT_NE(res.body().find("js/main.js"), std::string::npos); // the shell loads the flow
    const auto js = http_get(server_->port(), "/js/main.js");
    EXPECT_EQ(js.result(), http::status::ok);
    EXPECT_EQ(js[http::field::content_type], "text/javascript; charset=utf-8");
}

TEST_F(Http, TraversalOverTheWireNeverLeavesTheRoot)
{
    for (const char* target : {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/..%2fCMakeLists.txt",
                               "/js/..%2f..%2fCMakeLists.txt", "/..\\CMakeLists.txt", "/index.html%00"}) {
        const auto res = http_get(server_->port(), target);
        EXPECT_TRUE(res.result() == http::status::bad_request || res.result() == http::status::not_found) << target;
        EXPECT_EQ(res.body().find("cmake_minimum_required"), std::string::npos) << target;
    }
}

TEST_F(Http, OnlyGetAndHeadAreAllowed)
{
    boost::asio::io_context ioc;
    boost::beast::tcp_stream stream(ioc);
    stream.connect({boost::asio::ip::make_address("127.0.0.1"), server_->port()});
    http::request<http::string_body> req{http::verb::post, "/healthz", 11};
    req.set(http::field::host, "127.0.0.1");
    req.body() = "x";
    req.prepare_payload();
    http::write(stream, req);
    boost::beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(stream, buffer, res);
    EXPECT_EQ(res.result(), http::status::method_not_allowed);
}

TEST(Cli, BadOptionsGiveOneLineAndExitTwo)
{
    const auto unknown = run_clicker({"serve", "--bogus"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(std::count(unknown.output.begin(), unknown.output.end(), '\n'), 1);
    EXPECT_EQ(run_clicker({"serve", "--listen", "nonsense"}).exit_code, 2);
    EXPECT_EQ(run_clicker({"frobnicate"}).exit_code, 2);
    const auto help = run_clicker({"export", "--help"});
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.output.find("--db FILE"), std::string::npos);
    EXPECT_NE(run_clicker({"--help"}).output.find("serve"), std::string::npos);
}
