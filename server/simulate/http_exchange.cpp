#include "server/simulate/http_exchange.hpp"

namespace clicker::simulate {

namespace {

// Our API answers are small; anything larger is not the server we expect.
constexpr std::uint64_t answer_body_limit = 1024 * 1024;

} // namespace

void HttpExchange::run(net::asio::io_context& ioc, const net::tcp::endpoint& endpoint,
                       net::http::request<net::http::string_body> request, std::chrono::steady_clock::duration timeout,
                       Done done)
{
    auto exchange = std::make_shared<HttpExchange>(ioc, std::move(request), std::move(done));
    // Start on the strand, so every handler of this connection is serialised.
    net::asio::dispatch(exchange->stream_.get_executor(),
                        [exchange, endpoint, timeout] { exchange->start(endpoint, timeout); });
}

HttpExchange::HttpExchange(net::asio::io_context& ioc, net::http::request<net::http::string_body> request, Done done)
    : stream_(net::asio::make_strand(ioc)), request_(std::move(request)), done_(std::move(done))
{
    parser_.body_limit(answer_body_limit);
}

void HttpExchange::start(const net::tcp::endpoint& endpoint, std::chrono::steady_clock::duration timeout)
{
    // One deadline for the whole exchange: tcp_stream's timer keeps running across operations.
    stream_.expires_after(timeout);
    stream_.async_connect(endpoint, net::beast::bind_front_handler(&HttpExchange::on_connect, shared_from_this()));
}

void HttpExchange::on_connect(net::error_code ec)
{
    if (ec) {
        return fail("connect", ec);
    }
    net::error_code ignored;
    stream_.socket().set_option(net::tcp::no_delay(true), ignored); // as a browser's request goes out at once
    net::http::async_write(stream_, request_,
                           net::beast::bind_front_handler(&HttpExchange::on_write, shared_from_this()));
}

void HttpExchange::on_write(net::error_code ec, std::size_t)
{
    if (ec) {
        return fail("write", ec);
    }
    net::http::async_read(stream_, buffer_, parser_,
                          net::beast::bind_front_handler(&HttpExchange::on_read, shared_from_this()));
}

void HttpExchange::on_read(net::error_code ec, std::size_t)
{
    if (ec) {
        return fail("read", ec);
    }
    net::error_code ignored;
    stream_.socket().shutdown(net::tcp::socket::shutdown_both, ignored);
    stream_.socket().close(ignored);
    if (done_) {
        auto done = std::move(done_);
        done(parser_.release(), {});
    }
}

void HttpExchange::fail(const char* what, net::error_code ec)
{
    if (done_) {
        auto done = std::move(done_);
        done(std::nullopt, std::string(what) + ": " + (ec == net::beast::error::timeout ? "timed out" : ec.message()));
    }
}

} // namespace clicker::simulate
