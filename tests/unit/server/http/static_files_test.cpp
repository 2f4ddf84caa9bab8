#include "server/http/static_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace clicker::web;
namespace fs = std::filesystem;

namespace {

// A web root with a page, a module in a subfolder, a secret beside the root
// and symlinks that point in and out of it.
class StaticFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        base_ = fs::temp_directory_path() / ("clicker-static-" + std::to_string(::getpid()) + "-" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(base_);
        fs::create_directories(base_ / "web" / "js");
        write(base_ / "web" / "index.html", "<!doctype html>");
        write(base_ / "web" / "js" / "main.js", "export {}");
        write(base_ / "web" / "a..b.txt", "dots inside a name are fine");
        write(base_ / "secret.txt", "outside the root");
        fs::create_directories(base_ / "web-evil");
        write(base_ / "web-evil" / "x.html", "sibling with a shared prefix");
        fs::create_symlink(base_ / "secret.txt", base_ / "web" / "escape.txt");
        fs::create_symlink(base_ / "web" / "js" / "main.js", base_ / "web" / "alias.js");
        root_ = fs::canonical(base_ / "web");
    }
    void TearDown() override { fs::remove_all(base_); }

    static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

    Resolution status(std::string_view target) const { return resolve_static_path(root_, target).status; }

    fs::path base_;
    fs::path root_;
};

} // namespace

TEST_F(StaticFiles, ServesFilesUnderTheRoot)
{
    EXPECT_EQ(resolve_static_path(root_, "/").path, root_ / "index.html");
    EXPECT_EQ(resolve_static_path(root_, "/index.html").path, root_ / "index.html");
    EXPECT_EQ(resolve_static_path(root_, "/js/main.js").path, root_ / "js" / "main.js");
    EXPECT_EQ(resolve_static_path(root_, "/js/main.js?v=3#top").path, root_ / "js" / "main.js");
    EXPECT_EQ(resolve_static_path(root_, "/js/%6Dain.js").path, root_ / "js" / "main.js");
    EXPECT_EQ(status("/a..b.txt"), Resolution::ok);
    EXPECT_EQ(status("/alias.js"), Resolution::ok); // a symlink that stays inside
}

TEST_F(StaticFiles, RejectsEveryTraversalSpelling)
{
    for (const char* target : {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E/secret.txt",
                               "/..%2fsecret.txt", "/js/..%2F..%2Fsecret.txt", "/.%2e/secret.txt",
                               "/../web-evil/x.html", "//etc/passwd", "/%2fetc/passwd"}) {
        EXPECT_NE(status(target), Resolution::ok) << target;
    }
}

TEST_F(StaticFiles, RejectsBackslashNulAndBadEscapes)
{
    EXPECT_EQ(status("/..\\secret.txt"), Resolution::bad_request);
    EXPECT_EQ(status("/%5c..%5csecret.txt"), Resolution::bad_request);
    EXPECT_EQ(status("/index.html%00.js"), Resolution::bad_request);
    EXPECT_EQ(status("/%zz"), Resolution::bad_request);
    EXPECT_EQ(status("/%4"), Resolution::bad_request);
    EXPECT_EQ(status("index.html"), Resolution::bad_request);
    EXPECT_EQ(status(""), Resolution::bad_request);
    EXPECT_EQ(status("/" + std::string(2000, 'a')), Resolution::bad_request);
}

TEST_F(StaticFiles, RefusesSymlinksOutOfTheRoot)
{
    EXPECT_EQ(status("/escape.txt"), Resolution::not_found);
    // Through a folder that does not exist and back: every component is
    // resolved on disk, so the link is still followed out and refused
    // (tests/fuzz/fuzz_static_path found this with weakly_canonical).
    EXPECT_EQ(status("/missing/../escape.txt"), Resolution::not_found);
    EXPECT_EQ(status("/.web.%2f..%2fescape.txt"), Resolution::not_found);
    EXPECT_EQ(status("/missing/../alias.js"), Resolution::not_found);
}

TEST_F(StaticFiles, MissingFilesAndFoldersAreNotFound)
{
    EXPECT_EQ(status("/nope.html"), Resolution::not_found);
    EXPECT_EQ(status("/js"), Resolution::not_found); // a folder without a trailing slash is not a file
    EXPECT_EQ(status("/js/"), Resolution::not_found); // and js/ has no index.html
}

TEST(MimeType, KnownAndUnknownExtensions)
{
    EXPECT_EQ(mime_type("a/index.html"), "text/html; charset=utf-8");
    EXPECT_EQ(mime_type("main.js"), "text/javascript; charset=utf-8");
    EXPECT_EQ(mime_type("style.css"), "text/css; charset=utf-8");
    EXPECT_EQ(mime_type("x.svg"), "image/svg+xml");
    EXPECT_EQ(mime_type("x.php"), "application/octet-stream");
    EXPECT_EQ(mime_type("Makefile"), "application/octet-stream");
}

TEST(PercentDecode, DecodesAndRejects)
{
    std::string out;
    ASSERT_TRUE(percent_decode("/a%20b%2F%2e", out));
    EXPECT_EQ(out, "/a b/.");
    EXPECT_FALSE(percent_decode("%g0", out));
    EXPECT_FALSE(percent_decode("abc%", out));
}
