#pragma once
// Data too large for the repository (tests/fixtures/lambdas-2015/README.md)
// lives beside it, in CLICKER_SHARED_FIXTURES_DIR. A test that needs it calls
// CLICKER_NEED_SHARED_FIXTURE(dir, "lambdas-2015/people"): missing, the test
// skips with one line naming the folder, except under CI=true, where it fails.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace clicker::testing {

[[nodiscard]] inline std::filesystem::path shared_fixture(std::string_view relative)
{
    return std::filesystem::path(CLICKER_SHARED_FIXTURES_DIR) / relative;
}

[[nodiscard]] inline bool running_in_ci()
{
    const char* ci = std::getenv("CI");
    return ci != nullptr && std::string_view(ci) == "true";
}

} // namespace clicker::testing

#define CLICKER_NEED_SHARED_FIXTURE(dir, relative)                                                         \
    const std::filesystem::path dir = ::clicker::testing::shared_fixture(relative);                        \
    if (!std::filesystem::is_directory(dir)) {                                                             \
        if (::clicker::testing::running_in_ci()) {                                                         \
            FAIL() << "missing shared fixture folder " << dir << " (CI=true)";                             \
        }                                                                                                  \
        GTEST_SKIP() << "missing shared fixture folder " << dir;                                           \
    }
