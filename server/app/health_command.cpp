// clicker health: ask a running `clicker serve` for /healthz and exit 0 only
// when it answers "ok" (its database accepts writes). For the container's
// HEALTHCHECK and for scripts: a slim image carries no curl.
#include "server/app/commands.hpp"
#include "server/net/beast.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>
#include <regex>

namespace clicker::app {

namespace {

using namespace net;

int run_health(const cli::ParsedArgs& args)
{
    const std::string url = args.get_or("url", "http://127.0.0.1:8080/healthz");
    std::smatch m;
    static const std::regex http_url(R"(http://(\[[0-9a-fA-F:.]+\]|[A-Za-z0-9.-]+):(\d{1,5})(/[^\s]*)?)");
    if (!std::regex_match(url, m, http_url)) {
        std::cerr << "clicker health: --url must be http://HOST:PORT/PATH, e.g. http://127.0.0.1:8080/healthz\n";
        return 2;
    }
    std::string host = m[1].str();
    if (host.front() == '[') {
        host = host.substr(1, host.size() - 2);
    }
    const std::string target = m[3].matched ? m[3].str() : "/healthz";
    try {
        asio::io_context ioc;
        tcp::resolver resolver(ioc);
        beast::tcp_stream stream(ioc);
        stream.expires_after(std::chrono::seconds(5));
        stream.connect(resolver.resolve(host, m[2].str()));
        http::request<http::empty_body> req{http::verb::get, target, 11};
        req.set(http::field::host, host);
        req.set(http::field::connection, "close");
        http::write(stream, req);
        beast::flat_buffer buffer;
        http::response_parser<http::string_body> parser;
        parser.body_limit(64 * 1024);
        http::read(stream, buffer, parser);
        const auto& res = parser.get();
        const auto body = nlohmann::json::parse(res.body(), nullptr, false);
        const std::string status = body.is_object() ? body.value("status", "?") : "not JSON";
        std::cout << url << ": HTTP " << res.result_int() << ", status " << status << "\n";
        return res.result() == http::status::ok && status == "ok" ? 0 : 1;
    } catch (const std::exception& e) {
        std::cout << url << ": " << e.what() << "\n";
        return 1;
    }
}

} // namespace

Command health_command()
{
    return Command{cli::CommandSpec{"health",
                                    "Ask a running server for /healthz; exit 0 if it answers status ok, 1 otherwise "
                                    "(the container's HEALTHCHECK).",
                                    {
                                        {"url", "URL", "the health URL (default: http://127.0.0.1:8080/healthz)"},
                                    },
                                    {},
                                    {}},
                   run_health};
}

} // namespace clicker::app
