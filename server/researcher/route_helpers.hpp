#pragma once
// What every researcher route handler uses: JSON answers, the session guard
// (401 without a session; 403 for a state-changing request without same
// origin and the CSRF token), work on the area's pool, and query parameters.

#include "server/auth/sign_in_sessions.hpp"
#include "server/http/request.hpp"
#include "server/http/route_table.hpp"
#include "server/researcher/researcher_area.hpp"

#include <boost/asio/post.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace clicker::researcher {

using Area = std::shared_ptr<ResearcherArea>;
using RequestPtr = std::shared_ptr<web::Request>;
using AuthedHandler = std::function<void(const Area&, RequestPtr, const auth::SignInSession&, web::Respond)>;

[[nodiscard]] boost::beast::http::response<boost::beast::http::string_body>
json_answer(const web::Request& req, boost::beast::http::status status, const nlohmann::json& body);
[[nodiscard]] boost::beast::http::response<boost::beast::http::string_body>
error_answer(const web::Request& req, boost::beast::http::status status, std::string_view message);

[[nodiscard]] web::RouteHandler guarded(const Area& area, AuthedHandler handler);

// The percent-decoded value of `name` in the target's query string; nullopt
// when absent or malformed (`malformed` tells which).
[[nodiscard]] std::optional<std::string> query_param(std::string_view target, std::string_view name, bool& malformed);

// Runs `work` on the area's pool; an exception there becomes a 500.
template <class Work>
void on_pool(const Area& area, RequestPtr req, web::Respond respond, Work work)
{
    boost::asio::post(area->pool, [area, req, respond, work = std::move(work)]() mutable {
        try {
            work();
        } catch (const std::exception& e) {
            spdlog::error("researcher {}: {}", std::string(req->target()), e.what());
            respond(error_answer(*req, boost::beast::http::status::internal_server_error, "internal error"));
        }
    });
}

} // namespace clicker::researcher
