// Export files wait for their download in a directory only the server's
// user can enter, each file 0600 and never written over an existing one;
// all of it goes when the server stops.
#include "server/researcher/private_temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace {

unsigned mode_of(const std::filesystem::path& p)
{
    struct stat st {};
    EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
    return st.st_mode & 0777;
}

} // namespace

TEST(PrivateTempDir, FilesAre0600InADirectoryOnlyTheOwnerEnters)
{
    std::filesystem::path dir;
    {
        clicker::researcher::PrivateTempDir temp("clicker-test-exports");
        const auto a = temp.create_file("payments.csv");
        const auto b = temp.create_file("steps.csv");
        dir = a.parent_path();
        EXPECT_EQ(b.parent_path(), dir);
        EXPECT_EQ(mode_of(dir), 0700u);
        EXPECT_EQ(mode_of(a), 0600u);
        EXPECT_EQ(mode_of(b), 0600u);
        EXPECT_THROW((void)temp.create_file("payments.csv"), std::runtime_error) << "never over an existing file";
    }
    EXPECT_FALSE(std::filesystem::exists(dir));
}
