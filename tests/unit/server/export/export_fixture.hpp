#pragma once
// A hand-built study database written through the real storage::Writer with
// the real schema (migrations 0001-0005): three participants in two studies,
// survey answers, bonuses, external IDs, flow events, and four training
// sessions whose steps, presses, renders, clock samples, pauses and
// suggestions were chosen so that every exported value can be computed by
// hand (the tests do, in comments next to each expectation).

#include <filesystem>
#include <string>

namespace clicker::testing {

// The environment of every block and its true task (the target of blocks
// whose JSON names none).
inline const std::string fixture_environment = "Move to the blue room";
inline const std::string fixture_true_task = "blue";

// Creates `file` and fills it; returns when every row has committed.
void write_export_fixture(const std::filesystem::path& file);

} // namespace clicker::testing
