// A dog's model text kept deflated in memory comes back byte for byte, and
// bytes that are not what was deflated are refused, never half-read.
#include "server/language/deflated_text.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

using clicker::language::DeflatedText;
using clicker::language::deflate_text;
using clicker::language::inflate_text;

TEST(DeflatedText, TextComesBackByteForByte)
{
    std::string model = R"({"format": "clicker-language-model/1", "dataset": [)";
    for (int i = 0; i < 400; ++i) {
        model += R"({"tokens": ["agentInRoom", "agent", "room", "roomIsBlue", "room"], "weight": 0.0022015227861638363},)";
    }
    model += "]}";
    const auto deflated = deflate_text(model);
    EXPECT_EQ(deflated.size, model.size());
    EXPECT_LT(deflated.bytes.size(), model.size() / 5); // repetitive JSON shrinks
    EXPECT_EQ(inflate_text(deflated), model);

    EXPECT_EQ(inflate_text(deflate_text("")), "");
    std::string binary(70'000, '\0'); // every byte value, incompressible noise
    std::mt19937 random(7);
    for (auto& c : binary) {
        c = static_cast<char>(random() & 0xff);
    }
    EXPECT_EQ(inflate_text(deflate_text(binary)), binary);
}

TEST(DeflatedText, BytesThatAreNotTheDeflatedTextAreRefused)
{
    const auto deflated = deflate_text("move to the blue room, move to the blue room");
    DeflatedText cut = deflated;
    cut.bytes.resize(cut.bytes.size() / 2);
    EXPECT_THROW((void)inflate_text(cut), std::runtime_error);
    DeflatedText longer = deflated;
    longer.size += 1; // the text was shorter than the size kept with it
    EXPECT_THROW((void)inflate_text(longer), std::runtime_error);
    DeflatedText shorter = deflated;
    shorter.size -= 1;
    EXPECT_THROW((void)inflate_text(shorter), std::runtime_error);
    DeflatedText garbage{"not a zlib stream", 10};
    EXPECT_THROW((void)inflate_text(garbage), std::runtime_error);
}
