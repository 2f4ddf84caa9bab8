#include "server/researcher/export_jobs.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace clicker::researcher;

TEST(ExportJobs, ProgressThenDoneThenTheFileOnceToItsOwner)
{
    ExportJobs jobs;
    const auto id = jobs.create("alice", "steps.csv", 1000);
    ASSERT_TRUE(id);
    EXPECT_EQ(id->size(), 64u);
    auto s = jobs.status(*id, "alice");
    ASSERT_TRUE(s);
    EXPECT_EQ((*s)["state"], "running");
    EXPECT_EQ((*s)["rows_done"], 0);
    EXPECT_TRUE((*s)["rows_total"].is_null());
    jobs.progress(*id, 5000, 20000);
    s = jobs.status(*id, "alice");
    EXPECT_EQ((*s)["rows_done"], 5000);
    EXPECT_EQ((*s)["rows_total"], 20000);
    EXPECT_FALSE(jobs.status(*id, "bob"));
    EXPECT_FALSE(jobs.take(*id, "alice")); // not finished yet

    const auto file = clicker::testing::fresh_temp_dir("jobs") / "out.csv";
    std::ofstream(file) << "a\r\n";
    jobs.finish(*id, file, 20000, 2000);
    s = jobs.status(*id, "alice");
    EXPECT_EQ((*s)["state"], "done");
    EXPECT_EQ((*s)["rows_done"], 20000);
    EXPECT_FALSE(jobs.take(*id, "bob"));
    const auto taken = jobs.take(*id, "alice");
    ASSERT_TRUE(taken);
    EXPECT_EQ(*taken, file);
    EXPECT_TRUE(std::filesystem::exists(file)); // now the caller's
    EXPECT_FALSE(jobs.take(*id, "alice"));
    EXPECT_FALSE(jobs.status(*id, "alice"));
}

TEST(ExportJobs, AtMostTwoRunAndFinishedOnesExpireWithTheirFiles)
{
    ExportJobs jobs;
    const auto a = jobs.create("alice", "steps.csv", 0);
    const auto b = jobs.create("alice", "blocks.csv", 0);
    ASSERT_TRUE(a && b);
    EXPECT_FALSE(jobs.create("bob", "events.csv", 0));
    jobs.fail(*b, "disk full", 10);
    EXPECT_EQ((*jobs.status(*b, "alice"))["state"], "failed");
    EXPECT_EQ((*jobs.status(*b, "alice"))["error"], "disk full");
    EXPECT_TRUE(jobs.create("bob", "events.csv", 20)); // a failed job no longer runs

    const auto file = clicker::testing::fresh_temp_dir("jobs") / "done.csv";
    std::ofstream(file) << "a\r\n";
    jobs.finish(*a, file, 1, 100);
    jobs.expire(100 + job_lifetime_us); // not older than the lifetime yet
    EXPECT_TRUE(jobs.status(*a, "alice"));
    jobs.expire(101 + job_lifetime_us);
    EXPECT_FALSE(jobs.status(*a, "alice"));
    EXPECT_FALSE(std::filesystem::exists(file));
}
