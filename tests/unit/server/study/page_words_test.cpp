// The page words a study may set are the ones the pages read: "strings"
// (required ones have no fall-back, optional ones a generic one in
// web/js/flow/strings.js), a training block's "labels" (the training page's
// DEFAULT_LABELS) and a practice block's (the practice page's). A word the
// pages start to use must reach the checker's lists, or a typo in a study
// would pass `clicker check` and fall back in silence again.
#include "server/practice/practice_block.hpp"
#include "support/read_text.hpp"
#include "server/study/study.hpp"
#include "server/training/block_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace {

std::set<std::string> to_set(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

// The keys of `const NAME = { ... };` in a JavaScript file.
std::set<std::string> object_keys(const std::string& js, const std::string& name)
{
    const auto begin = js.find("const " + name + " = {");
    const auto end = js.find("};", begin);
    EXPECT_NE(begin, std::string::npos) << name;
    std::set<std::string> keys;
    if (begin == std::string::npos) {
        return keys;
    }
    const std::string block = js.substr(begin, end - begin);
    const std::regex key(R"([{,\n]\s*([a-z_]+):\s*['"`])");
    for (std::sregex_iterator it(block.begin(), block.end(), key), stop; it != stop; ++it) {
        keys.insert((*it)[1].str());
    }
    return keys;
}

const std::filesystem::path web_js = std::filesystem::path(CLICKER_SOURCE_DIR) / "web" / "js";

} // namespace

TEST(PageWords, TheStringsAreTheShellsWords)
{
    const std::filesystem::path flow = web_js / "flow";
    const std::set<std::string> fallbacks = object_keys(clicker::testing::read_text(flow / "strings.js"), "fallbacks");
    const auto required = to_set(clicker::study::required_string_keys());
    const auto optional = to_set(clicker::study::optional_string_keys());
    std::set<std::string> optional_in_js;
    for (const auto& k : fallbacks) {
        if (!required.count(k)) {
            optional_in_js.insert(k);
        }
    }
    EXPECT_EQ(optional, optional_in_js);

    // Every t('key') of the shell is one of the two lists.
    const std::regex use(R"(\bt\('([a-z_]+)'\))");
    std::size_t uses = 0;
    for (const auto& entry : std::filesystem::directory_iterator(flow)) {
        const std::string js = clicker::testing::read_text(entry.path());
        for (std::sregex_iterator it(js.begin(), js.end(), use), stop; it != stop; ++it) {
            const std::string k = (*it)[1].str();
            EXPECT_TRUE(required.count(k) || optional.count(k)) << k << " in " << entry.path().filename();
            ++uses;
        }
    }
    EXPECT_GT(uses, 20U);
}

TEST(PageWords, ABlocksLabelsAreTheTrainingPagesWords)
{
    EXPECT_EQ(clicker::training::block_label_keys(),
              object_keys(clicker::testing::read_text(web_js / "training" / "training_phase.js"), "DEFAULT_LABELS"));
}

TEST(PageWords, APracticeBlocksLabelsAreThePracticePagesWords)
{
    EXPECT_EQ(clicker::practice::practice_label_keys(),
              object_keys(clicker::testing::read_text(web_js / "practice" / "practice_phase.js"), "DEFAULT_LABELS"));
}
