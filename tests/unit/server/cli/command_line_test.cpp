#include "server/cli/command_line.hpp"

#include <gtest/gtest.h>

using namespace clicker::cli;

namespace {
const CommandSpec spec{"demo",
                       "A demo.",
                       {{"db", "FILE", "the database"}, {"verbose", "", "talk more"}, {"tag", "T", "tags", true}},
                       "DIR...",
                       "folders"};
} // namespace

TEST(CommandLine, ParsesValuesFlagsAndPositionals)
{
    const auto r = parse(spec, {"--db", "x.sqlite", "--verbose", "a", "--tag=1", "--tag", "2", "b"});
    ASSERT_TRUE(r.args);
    EXPECT_EQ(r.args->get("db"), "x.sqlite");
    EXPECT_TRUE(r.args->has("verbose"));
    EXPECT_EQ(r.args->all("tag"), (std::vector<std::string>{"1", "2"}));
    EXPECT_EQ(r.args->positionals(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(r.args->get_or("missing", "fallback"), "fallback");
}

TEST(CommandLine, ErrorsAreOneSentence)
{
    EXPECT_EQ(parse(spec, {"--nope"}).error, "unknown option '--nope' (see 'clicker demo --help')");
    EXPECT_EQ(parse(spec, {"--db"}).error, "option '--db' needs a value FILE");
    EXPECT_EQ(parse(spec, {"--db", "a", "--db", "b"}).error, "option '--db' given twice");
    EXPECT_EQ(parse(spec, {"--verbose=yes"}).error, "option '--verbose' takes no value");
    const CommandSpec no_positionals{"p", "P.", {}, {}, {}};
    EXPECT_EQ(parse(no_positionals, {"stray"}).error, "unexpected argument 'stray'");
}

TEST(CommandLine, HelpListsEveryOption)
{
    EXPECT_TRUE(parse(spec, {"--db", "x", "--help"}).help_requested);
    const std::string help = help_text(spec);
    EXPECT_NE(help.find("usage: clicker demo [options] DIR..."), std::string::npos);
    EXPECT_NE(help.find("--db FILE"), std::string::npos);
    EXPECT_NE(help.find("--verbose"), std::string::npos);
    EXPECT_NE(help.find("--tag T"), std::string::npos);
}
