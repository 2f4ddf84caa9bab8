#pragma once
// The log files are line based; some were written on Windows (CRLF).

#include <string>
#include <vector>

namespace clicker::learner::replay {

// The lines of a text, without their "\n" or "\r\n".
[[nodiscard]] std::vector<std::string> split_lines(const std::string& text);

} // namespace clicker::learner::replay
