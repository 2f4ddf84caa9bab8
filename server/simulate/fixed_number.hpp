#pragma once

#include <optional>
#include <string>

namespace clicker::simulate {

// A table cell: the value with a fixed number of decimals, "-" when absent.
std::string fixed_number(double v, int decimals);
std::string fixed_number(const std::optional<double>& v, int decimals);

} // namespace clicker::simulate
