#include "learner/language/tokenizer.hpp"

#include <gtest/gtest.h>

using clicker::learner::language::tokenize;
using Tokens = std::vector<std::string>;

TEST(Tokenize, LowerCasesAndSplitsOnWhitespace)
{
    EXPECT_EQ(tokenize("Move to the  blue\troom"), (Tokens{"move", "to", "the", "blue", "room"}));
}

TEST(Tokenize, DropsPunctuationAndEmptyTokens)
{
    EXPECT_EQ(tokenize("Take the red bag, please. - now!"), (Tokens{"take", "the", "red", "bag", "please", "now"}));
    EXPECT_EQ(tokenize("  ... "), Tokens{});
}
