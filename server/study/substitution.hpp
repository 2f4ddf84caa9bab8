#pragma once
// Condition references inside phase definitions, resolved per participant
// (docs/STUDY_FORMAT.md, "References"):
//   "$name.key"            the whole string is replaced by the value (any JSON)
//   "... ${name.key} ..."  the value (string or number) is spliced into text
//   {"$select": "name.key", "cases": {...}, "default": ...}
//                          the case named by the value (or the default)
// `name` is "condition" (every between factor's values merged), a factor's or
// a sequence's name (its current level/item, plus "id").

#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace clicker::study {

using Scope = std::map<std::string, nlohmann::json>;

// Returns the resolved copy; every unresolvable reference adds an error at
// `path` (extended to the offending value) and is left as written.
[[nodiscard]] nlohmann::json substitute(const nlohmann::json& value, const Scope& scope, const std::string& path,
                                        std::vector<StudyError>& errors);

} // namespace clicker::study
