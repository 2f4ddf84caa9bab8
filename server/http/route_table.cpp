#include "server/http/route_table.hpp"

namespace clicker::web {

void RouteTable::add(Route route) { routes_.push_back(std::move(route)); }

void RouteTable::add_sync(boost::beast::http::verb method, std::string path, SyncHandler handler, bool prefix)
{
    add(Route{method, std::move(path), prefix,
              [handler = std::move(handler)](Request&& req, Respond respond) { respond(handler(std::move(req))); }});
}

const Route* RouteTable::find(boost::beast::http::verb method, std::string_view path, bool& path_known) const
{
    path_known = false;
    for (const Route& r : routes_) {
        const bool matches = r.prefix ? path.substr(0, r.path.size()) == r.path : path == r.path;
        if (!matches) {
            continue;
        }
        path_known = true;
        if (r.method == method) {
            return &r;
        }
    }
    return nullptr;
}

std::string_view path_of(std::string_view target) { return target.substr(0, target.find('?')); }

std::string_view query_of(std::string_view target)
{
    const auto q = target.find('?');
    return q == std::string_view::npos ? std::string_view{} : target.substr(q + 1);
}

} // namespace clicker::web
