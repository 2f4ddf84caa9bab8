#pragma once
// What a Clicker database holds, in a few lines a person can check: every
// table's row count, each study's participants by status, the last activity.
// For `clicker backup` (what did I just copy?) and restore checks.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clicker::storage {

struct StudyParticipants {
    std::string study;
    std::map<std::string, std::int64_t> by_status; // "completed" -> 12
    [[nodiscard]] std::int64_t total() const;
};

struct DatabaseContents {
    int schema_version = 0;
    std::vector<std::pair<std::string, std::int64_t>> tables; // name, rows; in name order
    std::vector<StudyParticipants> studies;                   // in name order
    std::optional<std::int64_t> last_activity_us;             // newest participants.last_active_us
};

// Opens `file` read-only. Throws std::runtime_error naming the file.
[[nodiscard]] DatabaseContents read_contents(const std::filesystem::path& file);

// The lines `clicker backup` prints, each indented by two spaces.
[[nodiscard]] std::string describe(const DatabaseContents& contents);

} // namespace clicker::storage
