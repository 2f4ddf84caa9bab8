#include "server/participants/completion_target.hpp"

#include <gtest/gtest.h>

using namespace clicker::participants;

TEST(CompletionTarget, ProlificRedirectCarriesTheCode)
{
    const auto t = completion_target({}, {"prolific", "p1", "s1", ""}, "C1AB", "tok");
    EXPECT_EQ(t.kind, "redirect");
    EXPECT_EQ(t.url, "https://app.prolific.com/submissions/complete?cc=C1AB");
}

TEST(CompletionTarget, NoCodeMeansNoRedirect)
{
    EXPECT_EQ(completion_target({}, {"prolific", "p1", "s1", ""}, "", "tok").kind, "none");
    EXPECT_EQ(completion_target({}, {"direct", "", "", ""}, "C1", "tok").kind, "none");
}

TEST(CompletionTarget, PanelTemplateIsFilledAndEncoded)
{
    clicker::study::Recruitment r;
    r.panel = clicker::study::PanelAdapter{"pid", "sid", "https://panel.example/done?code={code}&id={id}&s={session}"};
    const auto t = completion_target(r, {"panel", "a b", "s&1", ""}, "X1", "tok");
    EXPECT_EQ(t.kind, "redirect");
    EXPECT_EQ(t.url, "https://panel.example/done?code=X1&id=a%20b&s=s%261");
}

TEST(CompletionTarget, MturkPostsTheFormToExternalSubmit)
{
    const auto t = completion_target({}, {"mturk", "W1", "A1", "https://www.mturk.com/"}, "", "tok9");
    EXPECT_EQ(t.kind, "form_post");
    EXPECT_EQ(t.url, "https://www.mturk.com/mturk/externalSubmit");
    EXPECT_EQ(t.fields.at("assignmentId"), "A1");
    EXPECT_EQ(t.fields.at("completion_token"), "tok9");
}
