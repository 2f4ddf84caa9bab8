#pragma once
// Bonus amounts are stored as the study wrote them ("1.50"); payments are
// summed in whole cents so that no float rounding reaches a payment file.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace clicker::exporting {

// "1.5" -> 150, "2" -> 200, "0.05" -> 5; empty for anything else (a sign,
// more than two decimals, letters).
[[nodiscard]] std::optional<std::int64_t> parse_cents(std::string_view amount);
// 150 -> "1.50".
[[nodiscard]] std::string format_cents(std::int64_t cents);

} // namespace clicker::exporting
