#include "server/withdrawal/withdrawal_request.hpp"

#include <gtest/gtest.h>

namespace {

namespace withdrawal = clicker::withdrawal;
using nlohmann::json;

std::string problem_of(const json& body)
{
    std::string problem;
    EXPECT_FALSE(withdrawal::parse_withdrawal(body, problem)) << body.dump();
    return problem;
}

} // namespace

TEST(WithdrawalRequest, NamesExactlyOneParticipantWithAKnownPanel)
{
    std::string problem;
    const auto by_pid = withdrawal::parse_withdrawal(json{{"external_id", "5f1a"}}, problem);
    ASSERT_TRUE(by_pid) << problem;
    EXPECT_EQ(by_pid->target.source, "prolific");
    EXPECT_EQ(by_pid->reason, "at the participant's request");
    const auto round = withdrawal::parse_withdrawal(withdrawal::to_json(*by_pid), problem);
    ASSERT_TRUE(round);
    EXPECT_EQ(round->target.external_id, "5f1a");

    const auto by_id = withdrawal::parse_withdrawal(json{{"participant_id", "u-1"}, {"reason", "email of 3 May"}}, problem);
    ASSERT_TRUE(by_id) << problem;
    EXPECT_EQ(by_id->reason, "email of 3 May");

    EXPECT_NE(problem_of(json::object()).find("exactly one"), std::string::npos);
    EXPECT_NE(problem_of(json{{"participant_id", "u"}, {"external_id", "x"}}).find("exactly one"), std::string::npos);
    EXPECT_NE(problem_of(json{{"external_id", "x"}, {"source", "prolifc"}}).find("source"), std::string::npos);
    EXPECT_NE(problem_of(json{{"participant_id", 12}}).find("participant_id"), std::string::npos);
    EXPECT_NE(problem_of(json{{"participant_id", "u"}, {"reason", std::string(501, 'r')}}).find("500"), std::string::npos);
    EXPECT_NE(problem_of(json::array()).find("object"), std::string::npos);
    EXPECT_NE(problem_of(json::parse("[1,", nullptr, false)).find("object"), std::string::npos);
}

TEST(WithdrawalRequest, UnlinkingNamesAStudyAndTakesADateOrNone)
{
    std::string problem;
    const auto r = withdrawal::parse_unlink(json{{"study", "s"}, {"before_us", 5}, {"force", true}}, problem);
    ASSERT_TRUE(r) << problem;
    EXPECT_EQ(r->before_us, 5);
    EXPECT_TRUE(r->force);
    const auto none = withdrawal::parse_unlink(withdrawal::to_json(withdrawal::UnlinkRequest{"s", std::nullopt, false, ""}), problem);
    ASSERT_TRUE(none) << problem;
    EXPECT_FALSE(none->before_us);
    EXPECT_FALSE(withdrawal::parse_unlink(json{{"before_us", 5}}, problem));
    EXPECT_FALSE(withdrawal::parse_unlink(json{{"study", "s"}, {"before_us", "2027-01-01"}}, problem));
    EXPECT_FALSE(withdrawal::parse_unlink(json{{"study", "s"}, {"force", 1}}, problem));

    EXPECT_EQ(withdrawal::parse_utc_date("1970-01-02"), 86'400'000'000LL);
    EXPECT_EQ(withdrawal::parse_utc_date("2027-03-01"), 1'803'859'200'000'000LL);
    for (const char* bad : {"2027-02-30", "2027-13-01", "27-01-01", "2027/01/01", "2027-01-1x", ""}) {
        EXPECT_FALSE(withdrawal::parse_utc_date(bad)) << bad;
    }
}
