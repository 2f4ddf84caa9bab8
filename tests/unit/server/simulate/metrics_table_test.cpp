// simulate --table reads each block's metrics from the export's own
// summaries (blocks.csv): the same strict-maximum tie rule and both readings
// of the first optimal policy. On the export fixture's s-1 (a tie at step 0,
// the target from step 1, lost at step 2, kept from step 3): first optimal
// policy after 2 actions and 0.5 s, stable after 4 actions and 3.00001 s, one
// tie. (The table used to break the tie for the alphabetically first task and
// report only the stable reading.)
#include "server/simulate/metrics_table.hpp"
#include "server/study/study.hpp"
#include "../export/export_fixture.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

TEST(MetricsTable, SharesBlocksCsvsTieRuleAndBothReadings)
{
    const auto dir = clicker::testing::fresh_temp_dir("metrics-table");
    clicker::testing::write_export_fixture(dir / "db.sqlite");
    clicker::study::Study study;
    study.name = "nfs";
    const auto rows = clicker::simulate::metrics_table(dir / "db.sqlite", study);
    ASSERT_EQ(rows.size(), 1u); // s-1: the study's one ended training block with a known target
    const auto& r = rows[0];
    EXPECT_EQ(r.condition, "constant 500 ms");
    EXPECT_EQ(r.blocks, 1);
    EXPECT_EQ(r.trained, 1);
    ASSERT_TRUE(r.mean_actions_to_optimal && r.mean_seconds_to_optimal);
    EXPECT_DOUBLE_EQ(*r.mean_actions_to_optimal, 2.0);
    EXPECT_DOUBLE_EQ(*r.mean_seconds_to_optimal, 0.5);
    ASSERT_TRUE(r.mean_actions_to_stable && r.mean_seconds_to_stable);
    EXPECT_DOUBLE_EQ(*r.mean_actions_to_stable, 4.0);
    EXPECT_DOUBLE_EQ(*r.mean_seconds_to_stable, 3.00001);
    EXPECT_EQ(r.ties, 1);
    std::filesystem::remove_all(dir);
}
