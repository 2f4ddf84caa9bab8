#pragma once
// One HTTP connection: read a request (with size and time limits), answer it,
// repeat; hand the socket to a WebSocketSession on an upgrade to /ws.

#include "server/net/beast.hpp"

#include <memory>
#include <optional>

namespace clicker::net {

struct ServerContext;

class HttpSession : public std::enable_shared_from_this<HttpSession> {
public:
    HttpSession(tcp::socket&& socket, ServerContext& context);
    ~HttpSession();
    HttpSession(const HttpSession&) = delete;
    HttpSession& operator=(const HttpSession&) = delete;

    void run();

private:
    void do_read();
    void on_read(error_code ec, std::size_t bytes);
    void on_write(bool keep_alive, error_code ec, std::size_t bytes);
    void do_close();

    beast::tcp_stream stream_;
    beast::flat_buffer buffer_;
    ServerContext& context_;
    std::optional<http::request_parser<http::string_body>> parser_;
    bool counted_ = true;
};

} // namespace clicker::net
