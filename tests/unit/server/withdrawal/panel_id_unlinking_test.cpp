#include "server/withdrawal/panel_id_unlinking.hpp"

#include "withdrawal_db.hpp"

#include <gtest/gtest.h>

namespace {

using clicker::testing::add_withdrawal_participant;
using clicker::testing::withdrawal_db;
namespace withdrawal = clicker::withdrawal;

long long count(SQLite::Database& db, const std::string& sql) { return db.execAndGet(sql).getInt64(); }

} // namespace

TEST(PanelIdUnlinking, RefusesWhileAParticipationIsUnfinishedUnlessForcedAndKeepsTheData)
{
    auto db = withdrawal_db();
    add_withdrawal_participant(*db, "p-done", "s", "completed", "PID-1", 1000);
    add_withdrawal_participant(*db, "p-out", "s", "screened_out", "PID-2", 1000);
    add_withdrawal_participant(*db, "p-now", "s", "active", "PID-3", 5000);
    add_withdrawal_participant(*db, "p-other", "other", "active", "PID-4", 1000);

    withdrawal::UnlinkRequest all{"s", std::nullopt, false, "alice"};
    const auto refused = withdrawal::unlink_panel_ids(*db, all, 9000);
    EXPECT_TRUE(refused.refused);
    EXPECT_EQ(refused.unfinished, 1U);
    EXPECT_EQ(refused.removed, 0U);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM external_ids"), 4);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM id_unlinks"), 0);

    // Only those who started before the active one: all finished.
    withdrawal::UnlinkRequest early{"s", 2000, false, "alice"};
    const auto done = withdrawal::unlink_panel_ids(*db, early, 9000);
    EXPECT_FALSE(done.refused);
    EXPECT_EQ(done.removed, 2U);
    EXPECT_EQ(done.participant_ids, (std::vector<std::string>{"p-done", "p-out"}));
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM external_ids WHERE study = 's'"), 1);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM external_ids WHERE study = 'other'"), 1);
    // The research data stay.
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM participants"), 4);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM training_steps"), 8);

    withdrawal::UnlinkRequest forced{"s", std::nullopt, true, "cli"};
    const auto rest = withdrawal::unlink_panel_ids(*db, forced, 9500);
    EXPECT_EQ(rest.removed, 1U);
    EXPECT_EQ(rest.unfinished, 1U);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM external_ids WHERE study = 's'"), 0);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM external_ids"), 1);
    EXPECT_EQ(count(*db, "SELECT COUNT(*) FROM id_unlinks"), 2);
    EXPECT_EQ(count(*db, "SELECT SUM(removed) FROM id_unlinks WHERE study = 's'"), 3);
    EXPECT_EQ(count(*db, "SELECT forced FROM id_unlinks WHERE unlinked_us = 9500"), 1);
}
