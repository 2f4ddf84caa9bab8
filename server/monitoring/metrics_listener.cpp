#include "server/monitoring/metrics_listener.hpp"

#include "server/monitoring/prometheus_text.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace clicker::monitoring {

using namespace net;

namespace {

constexpr int max_open = 8; // scrapers are few
constexpr std::size_t header_bytes = 4096;
constexpr std::chrono::seconds read_timeout{10};

class MetricsConnection : public std::enable_shared_from_this<MetricsConnection> {
public:
    MetricsConnection(tcp::socket&& socket, MetricsListener::Render render, std::shared_ptr<std::atomic<int>> open)
        : stream_(std::move(socket)), render_(std::move(render)), open_(std::move(open))
    {
        ++*open_;
    }
    ~MetricsConnection() { --*open_; }
    MetricsConnection(const MetricsConnection&) = delete;
    MetricsConnection& operator=(const MetricsConnection&) = delete;

    void run()
    {
        parser_.header_limit(header_bytes);
        parser_.body_limit(0);
        stream_.expires_after(read_timeout);
        http::async_read(stream_, buffer_, parser_,
                         beast::bind_front_handler(&MetricsConnection::on_read, shared_from_this()));
    }

private:
    void on_read(error_code ec, std::size_t)
    {
        if (ec) {
            return; // a timeout, a client gone, or a request too large: nothing to answer
        }
        const auto& req = parser_.get();
        const std::string_view target = req.target();
        const std::string_view path = target.substr(0, target.find('?'));
        auto res = std::make_shared<http::response<http::string_body>>();
        res->version(req.version());
        res->keep_alive(false);
        res->set(http::field::server, "clicker");
        res->set(http::field::cache_control, "no-store");
        if (path != "/metrics") {
            res->result(http::status::not_found);
            res->set(http::field::content_type, "text/plain; charset=utf-8");
            res->body() = "only /metrics is served here\n";
        } else if (req.method() != http::verb::get && req.method() != http::verb::head) {
            res->result(http::status::method_not_allowed);
            res->set(http::field::allow, "GET, HEAD");
            res->set(http::field::content_type, "text/plain; charset=utf-8");
            res->body() = "GET /metrics\n";
        } else {
            res->result(http::status::ok);
            res->set(http::field::content_type, prometheus_content_type);
            res->body() = render_();
        }
        res->prepare_payload();
        if (req.method() == http::verb::head) {
            res->body().clear(); // Content-Length stays that of the GET
        }
        http::async_write(stream_, *res, [self = shared_from_this(), res](error_code, std::size_t) {
            error_code ignored;
            self->stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
        });
    }

    beast::tcp_stream stream_;
    beast::flat_buffer buffer_;
    http::request_parser<http::empty_body> parser_;
    MetricsListener::Render render_;
    std::shared_ptr<std::atomic<int>> open_;
};

} // namespace

MetricsListener::MetricsListener(asio::io_context& ioc, const tcp::endpoint& endpoint, Render render)
    : ioc_(ioc), acceptor_(asio::make_strand(ioc)), render_(std::move(render))
{
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(asio::socket_base::max_listen_connections);
}

void MetricsListener::run() { do_accept(); }

void MetricsListener::do_accept()
{
    acceptor_.async_accept(asio::make_strand(ioc_),
                           beast::bind_front_handler(&MetricsListener::on_accept, shared_from_this()));
}

void MetricsListener::on_accept(error_code ec, tcp::socket socket)
{
    if (ec == asio::error::operation_aborted) {
        return;
    }
    if (ec) {
        spdlog::warn("metrics accept: {}", ec.message());
    } else if (open_->load() >= max_open) {
        error_code ignored;
        socket.close(ignored); // a scraper that does not read must not hold more
    } else {
        std::make_shared<MetricsConnection>(std::move(socket), render_, open_)->run();
    }
    do_accept();
}

} // namespace clicker::monitoring
