#pragma once
// Doubles as the 2015 Java code wrote them (Double.toString): the shortest
// digit string that reads back to the same double, in plain notation for
// 1e-3 <= |v| < 1e7 ("0.32", "0.4999999999999999") and in Java's scientific
// notation otherwise ("2.5E-5", "1.0E7"), always with a digit after the point.

#include <string>
#include <string_view>

namespace clicker::learner::replay {

[[nodiscard]] std::string java_double_to_string(double v);

// Reads a number written by Java (or any decimal/scientific spelling that
// std::from_chars accepts, plus "NaN", "Infinity", "-Infinity"). Throws
// std::invalid_argument unless the whole text is one number.
[[nodiscard]] double parse_java_double(std::string_view text);

} // namespace clicker::learner::replay
