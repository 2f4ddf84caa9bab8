#pragma once
// Tokenisation of English commands for the language model: ASCII
// lower-casing, split on whitespace, every punctuation character removed,
// empty tokens dropped ("Take the red bag, please." -> take the red bag
// please). The 2015 code split on single spaces and dropped standalone
// punctuation tokens without lower-casing; for the study's commands (single
// spaces, no punctuation, identical capitalisation) both give the same
// tokens up to case, and the model only compares tokens with tokens.

#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::language {

[[nodiscard]] std::vector<std::string> tokenize(std::string_view command);

} // namespace clicker::learner::language
