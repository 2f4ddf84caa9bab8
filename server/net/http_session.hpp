#pragma once
// One HTTP connection: read a request header (with its own deadline), then
// its body (with another), answer it, repeat; hand the socket to a
// WebSocketSession on an upgrade to /ws. While it waits for a header the
// connection may be closed for a newcomer (ConnectionTable).

#include "server/net/beast.hpp"
#include "server/net/connection_table.hpp"

#include <memory>
#include <optional>

namespace clicker::net {

struct ServerContext;

class HttpSession : public Evictable, public std::enable_shared_from_this<HttpSession> {
public:
    HttpSession(tcp::socket&& socket, ServerContext& context, ConnectionSlot slot);
    HttpSession(const HttpSession&) = delete;
    HttpSession& operator=(const HttpSession&) = delete;

    void run();
    void evict() override;

private:
    void do_read();
    void on_header(error_code ec, std::size_t bytes);
    void on_read(error_code ec, std::size_t bytes);
    void handle();
    void refuse_too_large(error_code ec);
    void on_write(bool keep_alive, error_code ec, std::size_t bytes);
    void do_close();

    beast::tcp_stream stream_;
    beast::flat_buffer buffer_;
    ServerContext& context_;
    ConnectionSlot slot_;
    std::optional<http::request_parser<http::string_body>> parser_;
};

} // namespace clicker::net
