#pragma once
// Building responses with the headers every answer carries.

#include <boost/beast/http.hpp>

#include <string>
#include <string_view>

namespace clicker::web {

// The Content-Security-Policy of every page: our own origin only, no inline
// script or style, no framing.
inline constexpr std::string_view content_security_policy =
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; font-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self'; frame-ancestors 'none'";

// The policy of the participant pages of a study that recruits on MTurk
// (legacy): the completion is a real form POST to
// <turkSubmitTo>/mturk/externalSubmit, and identity.cpp accepts only
// https *.mturk.com there, so form-action is widened to MTurk's two hosts
// (production and sandbox) and nothing else.
inline constexpr std::string_view mturk_content_security_policy =
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; font-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self' https://www.mturk.com https://workersandbox.mturk.com; frame-ancestors 'none'";

template <class Body, class Fields>
void add_security_headers(boost::beast::http::response<Body, Fields>& res)
{
    namespace http = boost::beast::http;
    res.set(http::field::server, "clicker");
    res.set("X-Content-Type-Options", "nosniff");
    res.set("Content-Security-Policy", content_security_policy);
    res.set("Referrer-Policy", "no-referrer");
    res.set("Cross-Origin-Opener-Policy", "same-origin");
}

// A small text or JSON answer.
[[nodiscard]] boost::beast::http::response<boost::beast::http::string_body>
text_response(boost::beast::http::status status, unsigned version, bool keep_alive, std::string body,
              std::string_view content_type = "text/plain; charset=utf-8");

} // namespace clicker::web
