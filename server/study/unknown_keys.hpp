#pragma once
// The message for a key study.json has but nothing reads: a typo such as
// "titel" or "prolifc" would otherwise fall back to a default in silence.
// Shared by the study checker, the training blocks' reader and the practice
// blocks' reader.

#include <set>
#include <string>

namespace clicker::study {

// "unknown field; did you mean \"title\"?" when one of `known` is a likely
// typo of `key` (at most two edits, transposed letters counting as one);
// else "unknown field; expected one of a, b, c".
[[nodiscard]] std::string unknown_key_message(const std::string& key, const std::set<std::string>& known);

// "$comment" may annotate any object of study.json; nothing reads it.
[[nodiscard]] inline bool is_comment_key(const std::string& key) { return key == "$comment"; }

} // namespace clicker::study
