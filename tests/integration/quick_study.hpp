#pragma once
// A copy of tests/fixtures/one-block-study that runs in seconds, and
// simulated trainers to match, for tests that run `clicker simulate
// --connect` against a real server.

#include <filesystem>

namespace clicker::testing {

// dir/study: the fixture with 250 and 400 ms steps instead of 500 and 2000,
// so a block of the trainers' patience takes seconds; its two speed
// conditions still exercise balanced assignment.
std::filesystem::path quick_study(const std::filesystem::path& dir);

// dir/trainers.json for `clicker simulate --trainers`: short page times, a
// patience of `patience_steps`, no one screened out or excluded.
std::filesystem::path quick_trainers(const std::filesystem::path& dir, int patience_steps);

} // namespace clicker::testing
