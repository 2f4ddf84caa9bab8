#pragma once
// The trainer's page of one training block, simulated: it speaks the
// WebSocket protocol's JSON text (docs/PROTOCOL.md) through a TrainingLink
// (straight to a TrainingSession in virtual time, or a WebSocket in real
// time) as a session::Peer, on the participant's scheduler. It draws each
// step (answers `rendered`), answers pings, and a simulated human judges
// each action through the block's BlockJudge: with feedback input by Loftin
// et al.'s generative model (Reward or Punish after a response delay), with
// action input (SfAA) by suggesting a move for the state on screen (Raza et
// al.'s ActionAssignmentTrainer). An input later than its step's window is
// received in a later window, exactly as a late human one would be.
// It presses "Finish training" when its stopping rule says so. Like the real
// page (web/js/training/connection.js), after a dropped connection it
// reconnects with a growing delay and sends again what the server has not
// acknowledged; its controls are off meanwhile.

#include "learner/trainers/action_assignment_trainer.hpp"
#include "learner/trainers/loftin_trainer.hpp"
#include "learner/trainers/response_delay.hpp"
#include "learner/trainers/trainer_population.hpp"
#include "server/session/clock.hpp"
#include "server/session/peer.hpp"
#include "server/session/scheduler.hpp"
#include "server/simulate/block_judge.hpp"
#include "server/simulate/participant_transport.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace clicker::simulate {

// How the simulated human treats one block.
struct PageBehaviour {
    std::shared_ptr<const BlockJudge> judge;
    learner::FeedbackStrategy strategy;
    std::vector<learner::trainers::StrategySwitch> schedule; // the block's strategy switches (by response number)
    learner::trainers::SpeedDependence speed;                // feedback chance by the interval the trainer saw
    bool inverted = false;            // did not understand: judges every action the wrong way round
    learner::trainers::ResponseDelay delay = learner::trainers::ResponseDelay::gamma();
    double key_share = 0.5;           // presses with the keyboard, the rest with the buttons
    int finish_progress = 2;          // "Finish training" once the judge's progress count reaches this
    int patience_steps = 150;         // "Finish training" after this many steps in any case
    double suggestion_error = 0.1;    // action input: a suggestion is a random wrong move
    double suggest_rate = 0.8;        // action input: suggests at all while a step is on screen
};

// What the page saw of the block.
struct PageResult {
    std::string stop_reason; // from `ended`; empty if the block never said so
    bool passed = false;
    int close_code = 0;
    std::int64_t steps = 0;
    std::int64_t presses = 0;
    std::int64_t suggestions = 0;
    std::int64_t acks = 0;
    std::int64_t errors = 0;
    std::string first_error;
};

class SimulatedPage final : public session::Peer, public std::enable_shared_from_this<SimulatedPage> {
public:
    // `done` runs once, posted on the scheduler, after the session closed the connection.
    SimulatedPage(std::shared_ptr<session::Scheduler> scheduler, PageBehaviour behaviour, std::uint64_t seed,
                  std::function<void(PageResult)> done);

    // Opens the block's connection (as the trainer's page does). `reconnect`
    // makes a new link to the same session after a drop (empty: never).
    void connect(std::shared_ptr<TrainingLink> link, std::function<std::shared_ptr<TrainingLink>()> reconnect = {});

    // session::Peer: called on the scheduler's thread.
    void send(std::string text) override;
    void close(int code, std::string reason) override;

private:
    void on_welcome(const nlohmann::json& m);
    void on_step(const nlohmann::json& m);
    void press(std::int64_t step, int value);
    void suggest(std::int64_t step, learner::ActionId action);
    void finish(std::int64_t step);
    void reply(const std::string& type, nlohmann::json body);
    // An input the server must store: kept until acknowledged.
    void reply_reliable(const std::string& type, nlohmann::json body);
    [[nodiscard]] bool try_reconnect(int code);
    void after(double seconds, std::function<void()> fn);
    [[nodiscard]] double page_ms() const;

    std::shared_ptr<session::Scheduler> scheduler_;
    PageBehaviour behaviour_;
    learner::Rng rng_;
    std::optional<learner::trainers::LoftinTrainer> trainer_;
    std::optional<learner::trainers::ActionAssignmentTrainer> suggester_; // action-input blocks only
    std::function<void(PageResult)> done_;
    std::shared_ptr<TrainingLink> link_;
    std::function<std::shared_ptr<TrainingLink>()> reconnect_;
    std::map<std::int64_t, std::string> unacked_; // seq -> the message, sent again after a reconnect
    bool connected_ = false;                      // welcomed on the current link
    bool ended_ = false;
    int attempt_ = 0;                             // reconnections since the last welcome
    session::SteadyTime opened_;
    PageResult result_;
    std::optional<learner::StateId> state_;
    std::optional<session::SteadyTime> last_step_at_; // when the previous step arrived
    std::int64_t next_seq_ = 0;
    bool finish_allowed_ = false;
    bool action_input_ = false;
    bool finishing_ = false;
    bool closed_ = false;
    int progress_ = 0;
    std::uint64_t next_timer_ = 0;
    std::map<std::uint64_t, std::unique_ptr<session::Timer>> timers_;
};

} // namespace clicker::simulate
