#pragma once
// One HTTP request of a simulated page on its own TCP connection (its own
// strand), with one deadline for connect, write and read together. A fresh
// connection per request keeps the client simple: the server closes idle
// keep-alive connections after 10 s, shorter than many of a participant's
// pauses, and a retried POST on a stale connection could submit twice.

#include "server/net/beast.hpp"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace clicker::simulate {

class HttpExchange : public std::enable_shared_from_this<HttpExchange> {
public:
    // The answer, or an error sentence ("connect: Connection refused") with no answer.
    using Done = std::function<void(std::optional<net::http::response<net::http::string_body>>, std::string error)>;

    // Runs `request` against `endpoint`; `done` runs once, on the connection's strand.
    static void run(net::asio::io_context& ioc, const net::tcp::endpoint& endpoint,
                    net::http::request<net::http::string_body> request, std::chrono::steady_clock::duration timeout,
                    Done done);

    HttpExchange(net::asio::io_context& ioc, net::http::request<net::http::string_body> request, Done done);

private:
    void start(const net::tcp::endpoint& endpoint, std::chrono::steady_clock::duration timeout);
    void on_connect(net::error_code ec);
    void on_write(net::error_code ec, std::size_t);
    void on_read(net::error_code ec, std::size_t);
    void fail(const char* what, net::error_code ec);

    net::beast::tcp_stream stream_;
    net::beast::flat_buffer buffer_;
    net::http::request<net::http::string_body> request_;
    net::http::response_parser<net::http::string_body> parser_;
    Done done_;
};

} // namespace clicker::simulate
