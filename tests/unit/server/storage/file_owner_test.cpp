// A command run as root leaves the database to the service user (the owner
// of the folder holding it). The failing case of issue 14: `admin add-user`
// under sudo made the file root's and the service could not save anything.
#include "server/storage/database.hpp"
#include "server/storage/file_owner.hpp"

#include "support/temp_dir.hpp"

#include <SQLiteCpp/Database.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

using clicker::storage::give_to_folder_owner;

namespace {

constexpr uid_t service_uid = 65534; // nobody
constexpr gid_t service_gid = 65534;

uid_t owner(const std::filesystem::path& p)
{
    struct stat st {};
    return ::lstat(p.c_str(), &st) == 0 ? st.st_uid : static_cast<uid_t>(-1);
}

} // namespace

TEST(FileOwner, RootsFilesAndFoldersGoToTheOwnerOfTheFolderAbove)
{
    if (::geteuid() != 0) {
        GTEST_SKIP() << "needs root (what the fix is for)";
    }
    const auto dir = clicker::testing::fresh_temp_dir("owner");
    const auto state = dir / "var-lib-clicker";
    std::filesystem::create_directories(state);
    ASSERT_EQ(::chown(state.c_str(), service_uid, service_gid), 0);
    const auto db = state / "study" / "clicker.sqlite"; // study/ is made by root below
    {
        auto conn = clicker::storage::open_database(db, clicker::storage::Access::read_write);
        conn->exec("INSERT INTO sessions VALUES ('a', 's', 'e', 1, 1, 1000, 0)");
        EXPECT_EQ(owner(db), 0U);
        EXPECT_EQ(owner(db.string() + "-wal"), 0U);
        // While open: the file, its -wal and -shm, and the folder root made.
        EXPECT_EQ(give_to_folder_owner(db), 4);
        EXPECT_EQ(owner(db.string() + "-wal"), service_uid);
        EXPECT_EQ(owner(db.string() + "-shm"), service_uid);
    }
    EXPECT_EQ(owner(db), service_uid);
    EXPECT_EQ(owner(state / "study"), service_uid);
    EXPECT_EQ(give_to_folder_owner(db), 0); // nothing of root's is left
}

TEST(FileOwner, FoldersOfRootAllTheWayUpAreLeftAlone)
{
    if (::geteuid() != 0) {
        GTEST_SKIP() << "needs root";
    }
    const auto dir = clicker::testing::fresh_temp_dir("owner");
    const auto db = dir / "clicker.sqlite";
    {
        auto conn = clicker::storage::open_database(db, clicker::storage::Access::read_write);
    }
    ASSERT_EQ(owner(dir), 0U); // /tmp/... is root's up to /
    EXPECT_EQ(give_to_folder_owner(db), 0);
    EXPECT_EQ(owner(db), 0U);
}
