#pragma once
// What the page kinds share: the study's own wording for error messages
// ("strings" in study.json, so every message a participant reads lives in
// the study folder), and the check of a field that names a text file.

#include "server/study/checker.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace clicker::phases {

// The study's message for `key` (the key itself when the study has none).
[[nodiscard]] std::string wording(const study::Study& s, const std::string& key);
// `text` with "{key}" replaced by `value` (the first occurrence).
[[nodiscard]] std::string fill(std::string text, const std::string& key, const std::string& value);
// A number as the message shows it: 3, not 3.000000.
[[nodiscard]] std::string number_text(double v);

// A field naming a rich-text file of the study folder, added to `files`.
void check_text_file(study::Checker& c, const nlohmann::json& obj, const std::string& path, const std::string& key,
                     bool required, std::set<std::string>& files);

} // namespace clicker::phases
