// One server per database file, and a clear line when the file cannot be written.
#include "server/storage/database_lock.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

using clicker::storage::DatabaseLock;
using clicker::storage::write_access_problem;

TEST(DatabaseLock, ASecondHolderIsRefusedWithTheFirstOnesNameUntilItLetsGo)
{
    const auto dir = clicker::testing::fresh_temp_dir("lock");
    const auto db = dir / "data" / "study.sqlite";
    std::string problem;
    auto first = DatabaseLock::acquire(db, "pid 1, clicker serve --listen 127.0.0.1:8081", problem);
    ASSERT_TRUE(first.has_value()) << problem;
    EXPECT_TRUE(std::filesystem::exists(dir / "data" / "study.sqlite.lock"));

    // flock conflicts between open files, so this process stands in for another.
    auto second = DatabaseLock::acquire(db, "pid 2", problem);
    EXPECT_FALSE(second.has_value());
    EXPECT_EQ(problem,
              "another clicker already serves " + db.string() +
                  " (pid 1, clicker serve --listen 127.0.0.1:8081); stop it first, or give this server its own --db");
    std::string holder;
    EXPECT_TRUE(DatabaseLock::held_by_another(db, holder));
    EXPECT_EQ(holder, "pid 1, clicker serve --listen 127.0.0.1:8081");

    first.reset();
    EXPECT_FALSE(DatabaseLock::held_by_another(db, holder));
    auto third = DatabaseLock::acquire(db, "pid 3", problem);
    EXPECT_TRUE(third.has_value()) << problem;
}

TEST(DatabaseLock, AKilledHolderLeavesNoStaleLock)
{
    const auto dir = clicker::testing::fresh_temp_dir("lock");
    const auto db = dir / "study.sqlite";
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        std::string problem;
        auto lock = DatabaseLock::acquire(db, "the child", problem);
        const char byte = lock ? 'y' : 'n';
        (void)::write(ready[1], &byte, 1);
        ::pause();
        std::_Exit(0);
    }
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ASSERT_EQ(byte, 'y');
    std::string holder;
    EXPECT_TRUE(DatabaseLock::held_by_another(db, holder));
    EXPECT_EQ(holder, "the child");
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    EXPECT_FALSE(DatabaseLock::held_by_another(db, holder));
    std::string problem;
    EXPECT_TRUE(DatabaseLock::acquire(db, "me", problem).has_value()) << problem;
    ::close(ready[0]);
    ::close(ready[1]);
}

TEST(WriteAccess, AWritableFolderAndFileHaveNoProblem)
{
    const auto dir = clicker::testing::fresh_temp_dir("access");
    EXPECT_EQ(write_access_problem(dir / "new" / "deeper" / "study.sqlite"), "");
    std::ofstream(dir / "study.sqlite") << "";
    EXPECT_EQ(write_access_problem(dir / "study.sqlite"), "");
    // Relative, in a folder not made yet (serve's default data/clicker.sqlite).
    EXPECT_EQ(write_access_problem("clicker-never-made-" + std::to_string(::getpid()) + "/study.sqlite"), "");
}

// As root every permission passes; the refusal is tested on real `clicker
// serve` processes run as another user (tests/integration/operations).
TEST(WriteAccess, AReadOnlyFolderOrFileIsNamed)
{
    if (::geteuid() == 0) {
        GTEST_SKIP() << "root may write anything";
    }
    const auto dir = clicker::testing::fresh_temp_dir("access");
    std::ofstream(dir / "study.sqlite-wal") << "";
    std::filesystem::permissions(dir / "study.sqlite-wal", std::filesystem::perms::owner_read);
    EXPECT_NE(
        write_access_problem(dir / "study.sqlite")
            .find("the database file " + (dir / "study.sqlite-wal").string() + " is not writable by this process"),
        std::string::npos);
    std::filesystem::permissions(dir, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    EXPECT_NE(write_access_problem(dir / "study.sqlite").find("the folder " + dir.string() + " is not writable"),
              std::string::npos);
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all);
}
