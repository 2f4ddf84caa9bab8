// Study-format pieces: the safe rich-text subset and condition references.
#include "server/study/rich_text.hpp"
#include "server/study/substitution.hpp"

#include <gtest/gtest.h>

using namespace clicker::study;
using nlohmann::json;

TEST(RichText, ParagraphsListsHeadingsEmphasisAndImages)
{
    const json nodes = parse_rich_text("# Title\n\nOne *two* **three**\nfour\n\n- a\n- b\n1. x\n\n![A dog](img/dog.png)\n");
    ASSERT_EQ(nodes.size(), 5u);
    EXPECT_EQ(nodes[0]["kind"], "h1");
    EXPECT_EQ(nodes[1]["kind"], "p");
    EXPECT_EQ(nodes[1]["inline"][1], (json{{"text", "two"}, {"style", "em"}}));
    EXPECT_EQ(nodes[1]["inline"][3], (json{{"text", "three"}, {"style", "strong"}}));
    EXPECT_EQ(nodes[1]["inline"][4]["text"], " four");
    EXPECT_EQ(nodes[2]["kind"], "ul");
    EXPECT_EQ(nodes[2]["items"].size(), 2u);
    EXPECT_EQ(nodes[3]["kind"], "ol");
    EXPECT_EQ(nodes[4], (json{{"kind", "img"}, {"alt", "A dog"}, {"src", "img/dog.png"}}));
    EXPECT_EQ(rich_text_images(nodes), std::vector<std::string>{"img/dog.png"});
}

TEST(RichText, TextMustBeUtf8)
{
    // What the page is sent is JSON, which holds only UTF-8: the loader
    // refuses a text file that is not (tests/fuzz/fuzz_rich_text found the
    // flow view failing on one).
    EXPECT_TRUE(is_valid_utf8("plain, \xC3\xA9t\xC3\xA9, \xE2\x9C\x94, \xF0\x9F\x90\x95"));
    for (const std::string bad : {"\xFF", "\xC3", "\xC0\xAF", "\xE0\x80\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "a\x80"}) {
        EXPECT_FALSE(is_valid_utf8(bad)) << bad;
    }
}

TEST(RichText, MarkupIsNeverInterpreted)
{
    const json nodes = parse_rich_text("<script>alert(1)</script> *unclosed");
    ASSERT_EQ(nodes.size(), 1u);
    EXPECT_EQ(nodes[0]["inline"][0]["text"], "<script>alert(1)</script> *unclosed");
}

TEST(Substitution, WholeValuesSplicesAndSelects)
{
    const Scope scope{{"condition", {{"ms", 500}, {"name", "Rex"}}}, {"dog", {{"id", "adaptive"}}}};
    std::vector<StudyError> errors;
    const json in = {{"a", "$condition.ms"},
                     {"b", "Train ${condition.name} now"},
                     {"c", {{"$select", "dog.id"}, {"cases", {{"adaptive", 1}, {"constant", 2}}}}},
                     {"d", {{"$select", "dog.id"}, {"cases", json::object()}, {"default", "x"}}},
                     {"e", "costs $5"}};
    const json out = substitute(in, scope, "/p", errors);
    EXPECT_TRUE(errors.empty());
    EXPECT_EQ(out["a"], 500);
    EXPECT_EQ(out["b"], "Train Rex now");
    EXPECT_EQ(out["c"], 1);
    EXPECT_EQ(out["d"], "x");
    EXPECT_EQ(out["e"], "costs $5");
}

TEST(Substitution, UnknownReferencesAreReportedWithTheirPath)
{
    std::vector<StudyError> errors;
    (void)substitute(json{{"x", {"$condition.nope"}}}, Scope{{"condition", json::object()}}, "/phases/2", errors);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(errors[0].path, "/phases/2/x/0");
}
