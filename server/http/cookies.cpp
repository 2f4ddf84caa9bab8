#include "server/http/cookies.hpp"

namespace clicker::web {

namespace {

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

// RFC 6265 cookie-octet: printable ASCII except space, '"', ',', ';', '\\'.
bool valid_value(std::string_view v)
{
    for (const char ch : v) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x21 || c > 0x7e || c == '"' || c == ',' || c == ';' || c == '\\') {
            return false;
        }
    }
    return true;
}

} // namespace

std::optional<std::string> cookie_value(std::string_view header, std::string_view name)
{
    if (name.empty()) {
        return std::nullopt;
    }
    while (!header.empty()) {
        const auto semi = header.find(';');
        const std::string_view pair = trim(header.substr(0, semi));
        header = semi == std::string_view::npos ? std::string_view{} : header.substr(semi + 1);
        const auto eq = pair.find('=');
        if (eq == std::string_view::npos) {
            continue;
        }
        if (trim(pair.substr(0, eq)) != name) {
            continue;
        }
        std::string_view value = trim(pair.substr(eq + 1));
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
            value = value.substr(1, value.size() - 2);
        }
        if (!valid_value(value)) {
            return std::nullopt;
        }
        return std::string(value);
    }
    return std::nullopt;
}

std::string participant_set_cookie(std::string_view token, bool secure, std::string_view path)
{
    std::string out(participant_cookie);
    out += '=';
    out += token;
    out += "; Path=";
    out += path;
    out += "; HttpOnly; SameSite=Lax";
    if (secure) {
        out += "; Secure";
    }
    return out;
}

} // namespace clicker::web
