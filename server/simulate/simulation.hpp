#pragma once
// `clicker simulate` in virtual time: a server context as `clicker serve`
// builds it (study, writer, study engine, participant routes, plan cache,
// session registry) with a VirtualScheduler instead of the I/O threads, and
// N simulated participants arriving one after another and running side by
// side. The database is the one a real study writes.

#include "server/simulate/simulated_participant.hpp"
#include "server/simulate/simulation_config.hpp"
#include "server/study/study.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace clicker::simulate {

struct SimulationResult {
    std::vector<ParticipantRecord> participants; // by number
    std::map<std::string, int> statuses;         // final flow status -> participants
    std::vector<int> cell_fill;                  // completed + active participants per cell
    double virtual_seconds = 0.0;                // virtual time from the first arrival to the last end
    double wall_seconds = 0.0;
    std::size_t write_jobs = 0;         // the writer's committed jobs and transactions
    std::size_t transactions = 0;
    std::int64_t steps = 0;
    std::int64_t presses = 0;
    std::int64_t suggestions = 0;      // SfAA action suggestions
    std::int64_t acknowledged = 0;     // presses and suggestions the server acknowledged (stored)
    std::int64_t practice_inputs = 0;  // practice moves and answers
    std::int64_t protocol_errors = 0;  // `error` messages the server sent the pages
    std::string first_protocol_error;
    std::vector<std::string> problems; // "participant N: why" for every participant that could not finish
};

// The study of config.study_dir, for either mode. Throws std::runtime_error
// (with clicker check's errors) for a study that does not load, or for
// trainers without a strategy.
[[nodiscard]] study::Study load_simulated_study(const SimulationConfig& config);

// Throws std::runtime_error for a study that does not load or a database that cannot be opened.
// `progress(done, total)` is called on the simulation thread as participants finish.
[[nodiscard]] SimulationResult run_simulation(const SimulationConfig& config,
                                              const std::function<void(int done, int total)>& progress = {});

} // namespace clicker::simulate
