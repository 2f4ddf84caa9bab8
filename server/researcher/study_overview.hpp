#pragma once
// Per study: its participants by state, the fill of every counterbalancing
// cell and the funnel, read from the participant tables (0002) and the
// training sessions (0003) in the caller's read snapshot.
//
// States partition the participants: "started" (not consented yet),
// "consented" (active, not running a block), "in_tutorial" (running a
// tutorial, verification or practice block now), "training" (running a
// training block now), "completed", "screened_out", "excluded", "declined",
// "abandoned". Funnel stages are cumulative: started, consented, passed
// screening (consented and not screened out), began training (opened a
// training block), completed.

#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

namespace SQLite {
class Database;
}

namespace clicker::researcher {

// One entry per study found in the database, plus `served` (the study this
// server runs) even before its first participant. The served study's cells
// come from its design (every cell, filled or not); other studies' from the
// cells their participants were given. Fill counts completed plus active
// participants, as balanced assignment does (server/flow/assignment.hpp).
[[nodiscard]] nlohmann::json study_overviews(SQLite::Database& db, const study::Study& served);

} // namespace clicker::researcher
