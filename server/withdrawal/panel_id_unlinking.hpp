#pragma once
// Unlinking: once a study's participants are paid, their panel ids
// (Prolific PIDs, MTurk worker ids) are deleted from external_ids, so the
// research data can no longer be tied to a person; the data stay. Clicker
// cannot see the panel's payments, so it refuses while a participation it
// would unlink has not finished (nobody has paid for it yet) unless forced.
// Each run leaves a row in id_unlinks (how many, when, by whom).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace SQLite {
class Database;
}

namespace clicker::withdrawal {

struct UnlinkRequest {
    std::string study;
    std::optional<std::int64_t> before_us; // only participations started before this; nullopt: all
    bool force = false;                    // unlink unfinished participations too
    std::string unlinked_by;               // a researcher's name, or "cli"
};

struct UnlinkReport {
    std::size_t removed = 0;                 // panel ids deleted
    std::size_t unfinished = 0;              // of the listed participations, those not finished
    bool refused = false;                    // unfinished ones and no force: nothing was changed
    std::vector<std::string> participant_ids; // whose panel id was deleted (for the server's memory)
};

// Call inside a transaction.
[[nodiscard]] UnlinkReport unlink_panel_ids(SQLite::Database& db, const UnlinkRequest& request, std::int64_t now_us);

} // namespace clicker::withdrawal
