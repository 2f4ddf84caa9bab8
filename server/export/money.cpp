#include "server/export/money.hpp"

namespace clicker::exporting {

std::optional<std::int64_t> parse_cents(std::string_view amount)
{
    const auto dot = amount.find('.');
    const std::string_view whole = amount.substr(0, dot);
    const std::string_view fraction = dot == std::string_view::npos ? std::string_view() : amount.substr(dot + 1);
    if (whole.empty() || whole.size() > 12 || fraction.size() > 2 ||
        (dot != std::string_view::npos && fraction.empty())) {
        return std::nullopt;
    }
    std::int64_t cents = 0;
    for (char c : whole) {
        if (c < '0' || c > '9') {
            return std::nullopt;
        }
        cents = cents * 10 + (c - '0');
    }
    std::int64_t frac = 0;
    for (std::size_t i = 0; i < 2; ++i) {
        const char c = i < fraction.size() ? fraction[i] : '0';
        if (c < '0' || c > '9') {
            return std::nullopt;
        }
        frac = frac * 10 + (c - '0');
    }
    return cents * 100 + frac;
}

std::string format_cents(std::int64_t cents)
{
    const std::string frac = std::to_string(cents % 100);
    return std::to_string(cents / 100) + "." + (frac.size() < 2 ? "0" : "") + frac;
}

} // namespace clicker::exporting
