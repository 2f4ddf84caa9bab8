#include "server/simulate/in_process_api.hpp"

#include "server/simulate/api_response.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/beast/http.hpp>

namespace clicker::simulate {

namespace http = boost::beast::http;

namespace {

std::string serialise(http::message_generator& gen)
{
    std::string out;
    boost::beast::error_code ec;
    while (!gen.is_done()) {
        const auto buffers = gen.prepare(ec);
        if (ec) {
            break;
        }
        std::size_t n = 0;
        for (const auto& b : buffers) {
            out.append(static_cast<const char*>(b.data()), b.size());
            n += b.size();
        }
        gen.consume(n);
    }
    return out;
}

ApiResponse parse_response(const std::string& wire)
{
    ApiResponse r;
    http::response_parser<http::string_body> parser;
    parser.eager(true);
    boost::beast::error_code ec;
    std::size_t used = 0;
    while (used < wire.size() && !parser.is_done()) {
        const std::size_t n = parser.put(boost::asio::buffer(wire.data() + used, wire.size() - used), ec);
        if (ec || n == 0) {
            break;
        }
        used += n;
    }
    if (!parser.is_done()) {
        r.status = 0;
        r.body = nlohmann::json(nlohmann::json::value_t::discarded);
        return r;
    }
    return api_response_of(parser.get());
}

} // namespace

void InProcessApi::call(http::verb method, const std::string& target, const std::string& body, const std::string& cookie,
                        std::function<void(ApiResponse)> done) const
{
    web::Request req = api_request(method, target, body, cookie, "simulate.invalid", true);
    bool path_known = false;
    const auto* route = routes_.find(method, web::path_of(target), path_known);
    if (!route) {
        done(ApiResponse{path_known ? 405 : 404, nlohmann::json::object(), ""});
        return;
    }
    route->handler(std::move(req), [done = std::move(done)](http::message_generator gen) {
        done(parse_response(serialise(gen)));
    });
}

} // namespace clicker::simulate
