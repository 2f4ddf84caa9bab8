#pragma once
// A participant of tests/fixtures/one-block-study walked through the
// participant API to its training block (a direct start, consent, the
// background survey answered validly), for tests that need a participant
// cookie that opens a training WebSocket.

#include <filesystem>
#include <string>

namespace clicker::testing {

[[nodiscard]] std::filesystem::path one_block_study();

// A copy of one-block-study in `dir` with both speed levels at `interval_ms`.
[[nodiscard]] std::filesystem::path one_block_study_at(const std::filesystem::path& dir, int interval_ms);

// The survey body one-block-study's background survey accepts.
[[nodiscard]] std::string one_block_survey_answers();

// A new participant at the training block: its cookie ("name=value").
// Fails the calling test (gtest) when a step is refused.
[[nodiscard]] std::string walk_to_training(unsigned short port);

} // namespace clicker::testing
