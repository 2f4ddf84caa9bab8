#pragma once
// A fresh temporary folder per test. Every folder made here is removed when
// the test process ends with every test passed, and kept (its path printed)
// when one failed, for inspection: a full test run writes about 1 GB of
// databases, which would otherwise pile up in /tmp run after run.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace clicker::testing {

namespace detail {

struct MadeFolders {
    std::mutex mutex;
    std::vector<std::filesystem::path> paths;
};

inline MadeFolders& made_folders()
{
    static auto* folders = new MadeFolders; // never destroyed: the exit handler reads it
    return *folders;
}

inline void remove_or_keep_made_folders()
{
    auto& folders = made_folders();
    std::lock_guard lock(folders.mutex);
    const bool passed = ::testing::UnitTest::GetInstance()->Passed();
    for (const auto& dir : folders.paths) {
        if (passed) {
            std::error_code ignored;
            std::filesystem::remove_all(dir, ignored);
        } else {
            std::fprintf(stderr, "kept for inspection: %s\n", dir.c_str());
        }
    }
}

} // namespace detail

// Makes `dir` empty and removes it when the process ends, if every test passed.
inline std::filesystem::path make_test_folder(const std::filesystem::path& dir)
{
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto& folders = detail::made_folders();
    std::lock_guard lock(folders.mutex);
    if (folders.paths.empty()) {
        std::atexit(detail::remove_or_keep_made_folders);
    }
    folders.paths.push_back(dir);
    return dir;
}

inline std::filesystem::path fresh_temp_dir(const std::string& tag)
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return make_test_folder(std::filesystem::temp_directory_path() /
                            ("clicker-" + tag + "-" + std::to_string(::getpid()) + "-" + info->test_suite_name() +
                             "-" + info->name()));
}

} // namespace clicker::testing
