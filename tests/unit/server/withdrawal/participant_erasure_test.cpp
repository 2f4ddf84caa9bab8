#include "server/withdrawal/participant_erasure.hpp"

#include "withdrawal_db.hpp"

#include <SQLiteCpp/Transaction.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using clicker::testing::add_withdrawal_participant;
using clicker::testing::rows_mentioning;
using clicker::testing::withdrawal_db;
namespace withdrawal = clicker::withdrawal;

long long total_rows(SQLite::Database& db)
{
    long long n = 0;
    for (const auto& t : clicker::testing::table_names(db)) {
        n += db.execAndGet("SELECT COUNT(*) FROM \"" + t + "\"").getInt64();
    }
    return n;
}

} // namespace

TEST(ParticipantErasure, DeletesEveryRowOfTheParticipantInEveryTableAndNoOneElses)
{
    auto db = withdrawal_db();
    add_withdrawal_participant(*db, "p-leaves", "need-for-speed", "completed", "PID-LEAVES");
    add_withdrawal_participant(*db, "p-stays", "need-for-speed", "completed", "PID-STAYS");
    // A table a later migration might add: found by its column, not by a list.
    db->exec("CREATE TABLE future_rows (participant_id TEXT NOT NULL REFERENCES participants (participant_id), x INTEGER)");
    db->exec("INSERT INTO future_rows VALUES ('p-leaves', 1), ('p-stays', 2)");
    const long long before = total_rows(*db);

    std::string problem;
    withdrawal::Target target;
    target.external_id = "PID-LEAVES";
    const auto found = withdrawal::find_participant(*db, target, problem);
    ASSERT_TRUE(found) << problem;
    EXPECT_EQ(found->participant_id, "p-leaves");
    EXPECT_EQ(found->status, "completed");
    SQLite::Transaction tx(*db);
    const std::size_t deleted = withdrawal::erase_participant(*db, *found, "asked by email", "alice", 9000);
    tx.commit();

    // participants, external_ids, consents, phase_results, flow_events,
    // training_sessions, two steps, one press, future_rows.
    EXPECT_EQ(deleted, 10U);
    EXPECT_EQ(total_rows(*db), before - 10 + 1); // + the tombstone
    for (const auto& t : clicker::testing::table_names(*db)) {
        EXPECT_EQ(rows_mentioning(*db, t, "leaves"), 0) << t;
    }
    EXPECT_EQ(rows_mentioning(*db, "training_steps", "s-p-stays"), 2);
    EXPECT_EQ(rows_mentioning(*db, "future_rows", "p-stays"), 1);
    SQLite::Statement tomb(*db, "SELECT study, withdrawn_us, reason, withdrawn_by FROM withdrawals");
    ASSERT_TRUE(tomb.executeStep());
    EXPECT_EQ(tomb.getColumn(0).getString(), "need-for-speed");
    EXPECT_EQ(tomb.getColumn(1).getInt64(), 9000);
    EXPECT_EQ(tomb.getColumn(2).getString(), "asked by email");
    EXPECT_EQ(tomb.getColumn(3).getString(), "alice");
    SQLite::Statement dangling(*db, "PRAGMA foreign_key_check");
    EXPECT_FALSE(dangling.executeStep()); // nothing points at a deleted row

    // Withdrawn already: nobody is found the second time.
    EXPECT_FALSE(withdrawal::find_participant(*db, target, problem));
    EXPECT_NE(problem.find("withdrawn already"), std::string::npos) << problem;
}

TEST(ParticipantErasure, APanelIdInTwoStudiesNeedsTheStudyNamed)
{
    auto db = withdrawal_db();
    add_withdrawal_participant(*db, "p-a", "study-a", "completed", "SAME-PID");
    add_withdrawal_participant(*db, "p-b", "study-b", "active", "SAME-PID");
    std::string problem;
    withdrawal::Target target;
    target.external_id = "SAME-PID";
    EXPECT_FALSE(withdrawal::find_participant(*db, target, problem));
    EXPECT_NE(problem.find("2 studies (study-a, study-b)"), std::string::npos) << problem;
    target.study = "study-b";
    const auto found = withdrawal::find_participant(*db, target, problem);
    ASSERT_TRUE(found) << problem;
    EXPECT_EQ(found->participant_id, "p-b");
    EXPECT_EQ(found->status, "active");
    EXPECT_EQ(found->cell, 0);
    // Another panel's id of the same text is someone else.
    target.source = "mturk";
    EXPECT_FALSE(withdrawal::find_participant(*db, target, problem));
    withdrawal::Target by_id;
    by_id.participant_id = "p-a";
    by_id.study = "study-b";
    EXPECT_FALSE(withdrawal::find_participant(*db, by_id, problem)); // p-a is not in study-b
}
