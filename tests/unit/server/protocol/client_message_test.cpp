#include "server/protocol/client_message.hpp"

#include <gtest/gtest.h>

using namespace clicker::protocol;

namespace {
std::string reason_of(std::string_view text)
{
    const auto m = parse_client_message(text);
    const auto* e = std::get_if<ParseError>(&m);
    return e ? e->reason : std::string{};
}
} // namespace

TEST(ClientMessage, ParsesAValidFeedback)
{
    const auto m = parse_client_message(R"({"v":1,"type":"feedback","seq":3,"step":12,"value":-1,"input":"key","t":1234.5})");
    const auto* f = std::get_if<FeedbackMessage>(&m);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->seq, 3);
    EXPECT_EQ(f->step, 12);
    EXPECT_EQ(f->value, -1);
    EXPECT_EQ(f->input, InputDevice::key);
    EXPECT_DOUBLE_EQ(f->client_time_ms, 1234.5);
}

TEST(ClientMessage, RejectsMalformedInputWithAReason)
{
    EXPECT_EQ(reason_of("not json"), "the message is not valid JSON");
    EXPECT_EQ(reason_of(""), "the message is not valid JSON");
    EXPECT_EQ(reason_of("[1,2]"), "a message must be a JSON object");
    EXPECT_EQ(reason_of(R"({"type":"feedback"})"), "unsupported protocol version (this server speaks v1)");
    EXPECT_EQ(reason_of(R"({"v":2,"type":"feedback"})"), "unsupported protocol version (this server speaks v1)");
    EXPECT_EQ(reason_of(R"({"v":1})"), "'type' must be a string");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"dance"})"), "unknown message type");
}

TEST(ClientMessage, ChecksEveryFeedbackField)
{
    const std::string ok_tail = R"(,"input":"button","t":5})";
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","step":1,"value":1)" + ok_tail), "'seq' must be a whole number");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":-1,"step":1,"value":1)" + ok_tail), "'seq' is out of range");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1.5,"step":1,"value":1)" + ok_tail),
              "'seq' must be a whole number");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":18446744073709551615,"step":1,"value":1)" + ok_tail),
              "'seq' is out of range");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1,"step":"3","value":1)" + ok_tail),
              "'step' must be a whole number");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1,"step":3,"value":0)" + ok_tail),
              "'value' must be 1 (reward) or -1 (punish)");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1,"step":3,"value":1,"input":"mouse","t":5})"),
              "'input' must be \"button\" or \"key\"");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1,"step":3,"value":1,"input":"key"})"),
              "'t' must be the page's performance.now() in milliseconds");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"feedback","seq":1,"step":3,"value":1,"input":"key","t":-4})"),
              "'t' must be the page's performance.now() in milliseconds");
}

TEST(ClientMessage, SurvivesHostileText)
{
    // Deep nesting, invalid UTF-8 and huge numbers must give errors, not crashes.
    EXPECT_FALSE(reason_of(std::string(5000, '[')).empty());
    EXPECT_FALSE(reason_of("{\"v\":1,\"type\":\"\xff\xfe\"}").empty());
    EXPECT_FALSE(reason_of(R"({"v":1e400,"type":"feedback"})").empty());
}
