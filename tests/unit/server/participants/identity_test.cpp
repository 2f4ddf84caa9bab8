#include "server/participants/identity.hpp"
#include "server/participants/query_string.hpp"

#include <gtest/gtest.h>

using namespace clicker::participants;
using clicker::study::Recruitment;

TEST(QueryString, DecodesPercentAndPlus)
{
    const auto q = parse_query("PROLIFIC_PID=abc%20d&STUDY_ID=s+1&bad=%zz&x=1&x=2");
    EXPECT_EQ(q.at("PROLIFIC_PID"), "abc d");
    EXPECT_EQ(q.at("STUDY_ID"), "s 1");
    EXPECT_FALSE(q.count("bad"));
    EXPECT_EQ(q.at("x"), "1");
    EXPECT_FALSE(url_decode("%4"));
    EXPECT_EQ(url_encode("a b/c"), "a%20b%2Fc");
}

TEST(Identity, ProlificReadsItsThreeParameters)
{
    const auto r = identify(Recruitment{}, parse_query("PROLIFIC_PID=p1&STUDY_ID=s1&SESSION_ID=x1"));
    ASSERT_TRUE(r.identity);
    EXPECT_EQ(r.identity->source, "prolific");
    EXPECT_EQ(r.identity->external_id, "p1");
    EXPECT_EQ(r.identity->study_ref, "s1");
    EXPECT_EQ(r.identity->session_ref, "x1");
}

TEST(Identity, BadIdsAndClosedStudiesAreRefused)
{
    EXPECT_FALSE(identify(Recruitment{}, parse_query("PROLIFIC_PID=")).identity);
    EXPECT_FALSE(identify(Recruitment{}, parse_query("PROLIFIC_PID=a%20b")).identity);
    Recruitment closed;
    closed.direct = false;
    const auto r = identify(closed, {});
    EXPECT_FALSE(r.identity);
    EXPECT_FALSE(r.error.empty());
}

TEST(Identity, DirectLinksHaveNoExternalId)
{
    Recruitment r;
    r.direct = true;
    const auto id = identify(r, {});
    ASSERT_TRUE(id.identity);
    EXPECT_EQ(id.identity->source, "direct");
    EXPECT_TRUE(id.identity->external_id.empty());
}

TEST(Identity, PanelUsesItsConfiguredParameters)
{
    Recruitment r;
    r.prolific = false;
    r.panel = clicker::study::PanelAdapter{"participantId", "assignmentId", "https://connect.example/complete?c={code}"};
    const auto id = identify(r, parse_query("participantId=w9&assignmentId=a7"));
    ASSERT_TRUE(id.identity);
    EXPECT_EQ(id.identity->source, "panel");
    EXPECT_EQ(id.identity->external_id, "w9");
    EXPECT_EQ(id.identity->session_ref, "a7");
}

TEST(Identity, MturkPreviewCreatesNobodyAndRealAssignmentsNeedAnMturkHost)
{
    Recruitment r;
    r.mturk = true;
    const auto preview = identify(r, parse_query("assignmentId=ASSIGNMENT_ID_NOT_AVAILABLE&hitId=h"));
    ASSERT_TRUE(preview.identity);
    EXPECT_TRUE(preview.identity->preview);
    EXPECT_FALSE(identify(r, parse_query("assignmentId=A1&workerId=W1&hitId=H&turkSubmitTo=https%3A%2F%2Fevil.example"))
                     .identity);
    // The host is compared whole: MTurk's name elsewhere in the address does not pass.
    for (const char* bad : {"https%3A%2F%2Fevil.example%2F%3F.mturk.com", "https%3A%2F%2Fwww.mturk.com.evil.example",
                            "http%3A%2F%2Fwww.mturk.com", "https%3A%2F%2Fevilmturk.com"}) {
        EXPECT_FALSE(identify(r, parse_query(std::string("assignmentId=A1&workerId=W1&hitId=H&turkSubmitTo=") + bad))
                         .identity)
            << bad;
    }
    const auto ok = identify(r, parse_query("assignmentId=A1&workerId=W1&hitId=H&turkSubmitTo=https%3A%2F%2Fworkersandbox.mturk.com"));
    ASSERT_TRUE(ok.identity);
    EXPECT_EQ(ok.identity->external_id, "W1");
    EXPECT_EQ(ok.identity->return_to, "https://workersandbox.mturk.com");
}
