#pragma once
// The safe rich-text subset of study text files, parsed on the server into
// plain JSON nodes the page builds with createElement/textContent (never
// HTML). docs/STUDY_FORMAT.md, "Text files":
//   blank line          paragraph break        "# " / "## "   headings
//   "- " lines          bulleted list          "1. " lines    numbered list
//   *text* / **text**   emphasis / strong      ![alt](file.png) an image from the study folder
// Output: [{"kind":"p"|"h1"|"h2"|"ul"|"ol"|"img", "inline":[...]|"items":[[...]]|"src","alt"}]
// with inline runs {"text": "...", "style": "plain"|"em"|"strong"}.

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace clicker::study {

// `text` must be valid UTF-8 (the loader refuses a text file that is not,
// is_valid_utf8): the nodes carry its bytes, and the JSON sent to the page
// cannot hold anything else.
[[nodiscard]] nlohmann::json parse_rich_text(std::string_view text);

// Strict UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF), as JSON requires.
[[nodiscard]] bool is_valid_utf8(std::string_view text);

// The image files a text names, to check they exist.
[[nodiscard]] std::vector<std::string> rich_text_images(const nlohmann::json& nodes);

} // namespace clicker::study
