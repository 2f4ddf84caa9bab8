#pragma once
// One simulated participant, start to end, through the same server code a
// browser uses: the participant API (a Prolific-style landing query, then
// each page's answers as the page would submit them) and, for every
// training-type phase, a SimulatedPage on the block's training connection,
// both through a ParticipantTransport (in process or over the network).
// Everything runs on the participant's scheduler; in virtual time, work done
// elsewhere (the writer) holds it.

#include "learner/core/types.hpp"
#include "learner/trainers/trainer_population.hpp"
#include "server/simulate/judge_cache.hpp"
#include "server/simulate/participant_transport.hpp"
#include "server/simulate/simulated_page.hpp"
#include "server/simulate/simulation_config.hpp"
#include "server/study/phase_kind.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>

namespace clicker::session {
class Scheduler;
}

namespace clicker::simulate {

// What the simulation shares with every participant; all outlive them.
struct Services {
    ParticipantTransport* transport = nullptr;
    std::shared_ptr<session::Scheduler> scheduler;
    JudgeCache* judges = nullptr;
    const TrainerConfig* trainers = nullptr;
    const study::PhaseCatalog* phase_kinds = nullptr; // the study's (what each page is)
};

struct ParticipantRecord {
    int number = 0;
    std::string status;        // the flow's final status: completed, screened_out, excluded, declined, ...
    std::string strategy;      // the simulated trainer's type (its population type or strategy name)
    bool understood = true;
    int pages = 0;             // non-training pages submitted
    int blocks = 0;            // training-type blocks run
    PageResult totals;         // summed over the blocks (stop_reason: the last block's)
    int practice_inputs = 0;   // practice moves and answers the server accepted
    std::string problem;       // why the simulation could not go on, if it could not
};

class SimulatedParticipant : public std::enable_shared_from_this<SimulatedParticipant> {
public:
    // `id_prefix` keeps the Prolific ids of different runs into one database apart.
    SimulatedParticipant(Services services, int number, std::uint64_t seed, std::function<void(ParticipantRecord)> done,
                         std::string id_prefix);
    void start();

private:
    void call(boost::beast::http::verb method, const std::string& target, const nlohmann::json& body,
              std::function<void(ApiResponse)> then);
    void show(const nlohmann::json& view);
    void submit(const nlohmann::json& phase);
    void run_block(const nlohmann::json& phase);
    void run_practice(const nlohmann::json& phase);
    void refresh();
    void stop(std::string problem = {});

    Services services_;
    learner::Rng rng_;
    ParticipantRecord record_;
    learner::trainers::TrainerProfile profile_;
    bool sees_colours_ = true;
    std::string cookie_;
    std::string id_prefix_;
    std::function<void(ParticipantRecord)> done_;
    std::unique_ptr<session::Timer> think_timer_;
    int last_index_ = -1;
    int last_attempt_ = -1;
    int repeats_ = 0;
};

} // namespace clicker::simulate
