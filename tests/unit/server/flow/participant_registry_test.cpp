// The flow engine's participants in memory: found by token digest, id and
// panel id; the time indices follow status and activity changes, so timed-out
// and idle participants are found without scanning everyone.
#include "server/flow/participant_registry.hpp"

#include <gtest/gtest.h>

using namespace clicker::flow;

namespace {

std::shared_ptr<Participant> participant(const std::string& id, Status status, std::int64_t last_active,
                                         const std::string& pid = "")
{
    auto p = std::make_shared<Participant>();
    p->id = id;
    p->token_digest = "digest-" + id;
    p->status = status;
    p->last_active_us = last_active;
    p->source = pid.empty() ? "direct" : "prolific";
    p->external_id = pid;
    return p;
}

std::vector<std::string> ids(const std::vector<std::shared_ptr<Participant>>& ps)
{
    std::vector<std::string> out;
    for (const auto& p : ps) {
        out.push_back(p->id);
    }
    return out;
}

} // namespace

TEST(ParticipantRegistry, FindsByTokenDigestIdAndPanelId)
{
    ParticipantRegistry r;
    r.add(participant("a", Status::started, 10, "PID-A"));
    r.add(participant("b", Status::active, 20));
    EXPECT_EQ(r.by_token_digest("digest-a")->id, "a");
    EXPECT_EQ(r.by_id("b")->id, "b");
    EXPECT_EQ(r.by_external("prolific", "PID-A")->id, "a");
    EXPECT_EQ(r.by_external("panel", "PID-A"), nullptr);
    EXPECT_EQ(r.by_token_digest("nope"), nullptr);
    // Adding one that is already here keeps the one in memory.
    const auto again = r.add(participant("a", Status::completed, 99, "PID-A"));
    EXPECT_EQ(again->status, Status::started);
    EXPECT_EQ(r.size(), 2U);
}

TEST(ParticipantRegistry, TimeIndicesFollowStatusAndActivity)
{
    ParticipantRegistry r;
    auto a = r.add(participant("a", Status::active, 100));
    auto b = r.add(participant("b", Status::active, 50));
    auto c = r.add(participant("c", Status::started, 70));
    r.add(participant("d", Status::completed, 10));
    EXPECT_EQ(ids(r.active_before(101)), (std::vector<std::string>{"b", "a"}));
    EXPECT_EQ(ids(r.active_before(100)), (std::vector<std::string>{"b"}));
    EXPECT_EQ(ids(r.unconsented_before(1000)), (std::vector<std::string>{"c"}));
    // Activity moves b to the back; a finished participant leaves both indices.
    b->last_active_us = 200;
    r.reindex(*b);
    a->status = Status::abandoned;
    r.reindex(*a);
    EXPECT_EQ(ids(r.active_before(1000)), (std::vector<std::string>{"b"}));
    // Consent moves c to the active index; a new token digest replaces the old one.
    c->status = Status::active;
    c->token_digest = "rotated";
    r.reindex(*c);
    EXPECT_EQ(ids(r.unconsented_before(1000)), std::vector<std::string>{});
    EXPECT_EQ(ids(r.active_before(1000)), (std::vector<std::string>{"c", "b"}));
    EXPECT_EQ(r.by_token_digest("digest-c"), nullptr);
    EXPECT_EQ(r.by_token_digest("rotated")->id, "c");
    EXPECT_EQ(r.unconsented(), 0U);
}

TEST(ParticipantRegistry, ARemovedParticipantIsGoneFromEveryIndex)
{
    ParticipantRegistry r;
    auto a = r.add(participant("a", Status::started, 10, "PID-A"));
    r.remove(*a);
    EXPECT_EQ(r.by_id("a"), nullptr);
    EXPECT_EQ(r.by_token_digest("digest-a"), nullptr);
    EXPECT_EQ(r.by_external("prolific", "PID-A"), nullptr);
    EXPECT_TRUE(r.unconsented_before(1000).empty());
    EXPECT_EQ(r.size(), 0U);
}
