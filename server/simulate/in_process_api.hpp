#pragma once
// The participant API as a browser calls it, without a socket: a request is
// built as Beast would parse it, handed to the route the server registered
// (server/api), and the handler's answer is serialised and parsed back, so
// status, JSON body and Set-Cookie go through exactly the code a page meets.

#include "server/http/route_table.hpp"
#include "server/simulate/api_response.hpp"

#include <functional>
#include <string>

namespace clicker::simulate {

class InProcessApi {
public:
    // `routes` must outlive this object.
    explicit InProcessApi(const web::RouteTable& routes) : routes_(routes) {}

    // Calls the route for (method, target). `done` runs on whichever thread
    // the handler answers on (often the writer thread, after the commit).
    void call(boost::beast::http::verb method, const std::string& target, const std::string& body,
              const std::string& cookie, std::function<void(ApiResponse)> done) const;

private:
    const web::RouteTable& routes_;
};

} // namespace clicker::simulate
