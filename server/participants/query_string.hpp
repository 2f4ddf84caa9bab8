#pragma once
// Decoding an application/x-www-form-urlencoded query ("a=1&b=x%20y").

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace clicker::participants {

// Percent-decodes (and '+' to space); nullopt on a malformed escape.
[[nodiscard]] std::optional<std::string> url_decode(std::string_view s);
[[nodiscard]] std::string url_encode(std::string_view s);

// Every parameter (the first occurrence wins); malformed pairs are skipped.
[[nodiscard]] std::map<std::string, std::string> parse_query(std::string_view query);

} // namespace clicker::participants
