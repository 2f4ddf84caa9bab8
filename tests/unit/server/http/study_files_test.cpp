// Study images at /study/<path>: only image files, only inside the study
// folder however the path is spelled; and the researcher cookie read through
// the shared RFC 6265 reader.
#include "server/http/responses.hpp"
#include "server/http/study_files.hpp"
#include "server/researcher/request_auth.hpp"

#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

using clicker::web::Resolution;
using clicker::web::resolve_study_image;

void touch(const std::filesystem::path& file)
{
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << "x";
}

struct StudyFolder : ::testing::Test {
    std::filesystem::path root;
    std::filesystem::path study;
    void SetUp() override
    {
        root = clicker::testing::fresh_temp_dir("study-files");
        study = root / "studies" / "s";
        touch(study / "study.json");
        touch(study / "texts" / "consent.md");
        touch(study / "images" / "room.png");
        touch(study / "images" / "photo.JPG");
        touch(study / "images" / "icon.svg");
        touch(root / "studies" / "other" / "secret.png");
        study = std::filesystem::canonical(study);
    }
    void TearDown() override { std::filesystem::remove_all(root); }
};

TEST_F(StudyFolder, ServesImagesInsideTheFolder)
{
    const auto png = resolve_study_image(study, "/study/images/room.png");
    ASSERT_EQ(png.status, Resolution::ok);
    EXPECT_EQ(png.path, study / "images" / "room.png");
    EXPECT_EQ(resolve_study_image(study, "/study/images/photo.JPG").status, Resolution::ok);
    EXPECT_EQ(resolve_study_image(study, "/study/images/room.png?v=2").status, Resolution::ok);
    EXPECT_EQ(resolve_study_image(study, "/study/images/%72oom.png").status, Resolution::ok);
}

TEST_F(StudyFolder, RefusesEverythingElse)
{
    EXPECT_EQ(resolve_study_image(study, "/study/study.json").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/texts/consent.md").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/images/icon.svg").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/images/missing.png").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/images/").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/other/images/room.png").status, Resolution::not_found);
}

TEST_F(StudyFolder, PathsThatLeaveTheFolderAreRefused)
{
    EXPECT_EQ(resolve_study_image(study, "/study/../other/secret.png").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/%2e%2e/other/secret.png").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/images/..%2f..%2fother/secret.png").status, Resolution::not_found);
    EXPECT_EQ(resolve_study_image(study, "/study/images%5croom.png").status, Resolution::bad_request);
    EXPECT_EQ(resolve_study_image(study, "/study/images/room.png%00.txt").status, Resolution::bad_request);
    EXPECT_EQ(resolve_study_image(study, "/study/images/%zz.png").status, Resolution::bad_request);
}

TEST_F(StudyFolder, ASymlinkOutOfTheFolderIsRefused)
{
    std::filesystem::create_symlink(root / "studies" / "other" / "secret.png", study / "images" / "link.png");
    EXPECT_EQ(resolve_study_image(study, "/study/images/link.png").status, Resolution::not_found);
}

TEST(StudyImages, OnlyRasterImageTypes)
{
    EXPECT_TRUE(clicker::web::is_study_image("a.png"));
    EXPECT_TRUE(clicker::web::is_study_image("a.jpeg"));
    EXPECT_TRUE(clicker::web::is_study_image("a.GIF"));
    EXPECT_TRUE(clicker::web::is_study_image("a.webp"));
    EXPECT_FALSE(clicker::web::is_study_image("a.svg"));
    EXPECT_FALSE(clicker::web::is_study_image("a.md"));
    EXPECT_FALSE(clicker::web::is_study_image("png"));
}

TEST(ContentSecurityPolicy, OnlyTheMturkPolicyPostsFormsOffSite)
{
    const std::string strict(clicker::web::content_security_policy);
    const std::string mturk(clicker::web::mturk_content_security_policy);
    EXPECT_NE(strict.find("form-action 'self';"), std::string::npos);
    EXPECT_NE(mturk.find("form-action 'self' https://www.mturk.com https://workersandbox.mturk.com;"), std::string::npos);
    // Everything but form-action is the same.
    const auto without_form_action = [](std::string p) {
        const auto at = p.find("form-action");
        return p.erase(at, p.find(';', at) - at);
    };
    EXPECT_EQ(without_form_action(strict), without_form_action(mturk));
}

TEST(ResearcherCookie, ReadThroughTheSharedReader)
{
    const std::string token(64, 'a');
    clicker::web::Request req;
    req.set(boost::beast::http::field::cookie, "clicker_participant=p; clicker_researcher=\"" + token + "\"");
    EXPECT_EQ(clicker::researcher::session_token(req), token); // quoted values are RFC 6265
    req.set(boost::beast::http::field::cookie, "xclicker_researcher=" + token);
    EXPECT_EQ(clicker::researcher::session_token(req), "");
    req.set(boost::beast::http::field::cookie, "clicker_researcher=" + std::string(63, 'a'));
    EXPECT_EQ(clicker::researcher::session_token(req), "");
    req.set(boost::beast::http::field::cookie, "clicker_researcher=" + std::string(64, 'G'));
    EXPECT_EQ(clicker::researcher::session_token(req), "");
}

} // namespace
