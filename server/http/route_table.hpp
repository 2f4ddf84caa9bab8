#pragma once
// The HTTP API: a table of {method, path, handler}. Each area registers its
// own routes (serve_command wires them), each handler holding what it needs;
// anything no route claims goes to the fallback (the static site). Handlers
// may answer later, from another thread (e.g. after the writer committed),
// by calling `respond` exactly once.

#include "server/http/request.hpp"

#include <boost/beast/http.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::web {

// Thread-safe: the connection posts the write to its own strand.
using Respond = std::function<void(boost::beast::http::message_generator)>;
using RouteHandler = std::function<void(Request&&, Respond)>;
using SyncHandler = std::function<boost::beast::http::message_generator(Request&&)>;

struct Route {
    boost::beast::http::verb method = boost::beast::http::verb::get;
    std::string path;    // exact, or a prefix ending in '/' when prefix is true
    bool prefix = false;
    RouteHandler handler;
};

class RouteTable {
public:
    void add(Route route);
    // For handlers that answer at once.
    void add_sync(boost::beast::http::verb method, std::string path, SyncHandler handler, bool prefix = false);

    // The route for a method and path (query string already removed);
    // `path_known` tells a 405 (another method has this path) from a 404.
    [[nodiscard]] const Route* find(boost::beast::http::verb method, std::string_view path, bool& path_known) const;

    // What answers a GET or HEAD no route claims; none: 404.
    void set_fallback(SyncHandler handler) { fallback_ = std::move(handler); }
    [[nodiscard]] const SyncHandler& fallback() const { return fallback_; }

private:
    std::vector<Route> routes_;
    SyncHandler fallback_;
};

// The query string of a target, without '?', or empty.
[[nodiscard]] std::string_view query_of(std::string_view target);
[[nodiscard]] std::string_view path_of(std::string_view target);

} // namespace clicker::web
