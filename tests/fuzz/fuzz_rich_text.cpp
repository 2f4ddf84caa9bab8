// The rich-text parser of study text files (study::parse_rich_text): never
// throws, every node is one the page knows, and the result of a valid UTF-8
// text serialises to JSON the way the server sends it (the loader refuses
// a text file that is not UTF-8; found by this target).
#include "fuzz_check.hpp"
#include "server/study/rich_text.hpp"

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

using nlohmann::json;

namespace {

bool valid_runs(const json& runs)
{
    if (!runs.is_array()) {
        return false;
    }
    static const std::set<std::string> styles{"plain", "em", "strong"};
    for (const auto& r : runs) {
        if (!r.is_object() || !r.contains("text") || !r["text"].is_string() || !styles.count(r.value("style", ""))) {
            return false;
        }
    }
    return true;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const json nodes = clicker::study::parse_rich_text(text);
    FUZZ_CHECK(nodes.is_array());
    for (const auto& n : nodes) {
        const std::string kind = n.value("kind", "");
        if (kind == "p" || kind == "h1" || kind == "h2") {
            FUZZ_CHECK(valid_runs(n["inline"]));
        } else if (kind == "ul" || kind == "ol") {
            FUZZ_CHECK(n["items"].is_array());
            for (const auto& item : n["items"]) {
                FUZZ_CHECK(valid_runs(item));
            }
        } else {
            FUZZ_CHECK(kind == "img" && n["src"].is_string() && n["alt"].is_string());
        }
    }
    (void)clicker::study::rich_text_images(nodes);
    // The flow view is sent with json::dump, which throws on invalid UTF-8:
    // what the loader lets through (valid UTF-8) must serialise.
    if (clicker::study::is_valid_utf8(text)) {
        (void)nodes.dump();
    }
    return 0;
}
