#include "learner/language/tokenizer.hpp"

#include <cctype>

namespace clicker::learner::language {

std::vector<std::string> tokenize(std::string_view command)
{
    std::vector<std::string> tokens;
    std::string current;
    const auto flush = [&] {
        if (!current.empty()) {
            tokens.push_back(std::move(current));
            current.clear();
        }
    };
    for (const char ch : command) {
        const auto c = static_cast<unsigned char>(ch);
        if (std::isspace(c) != 0) {
            flush();
        } else if (std::ispunct(c) == 0) {
            current.push_back(static_cast<char>(std::tolower(c)));
        }
    }
    flush();
    return tokens;
}

} // namespace clicker::learner::language
