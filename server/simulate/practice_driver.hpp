#pragma once
// The practice page of one practice phase, simulated (Raza et al.'s
// practice_control and practice_feedback, docs/PARTICIPANT_API.md
// "Practice phases"): it asks GET /api/practice for the view, then sends
// what web/js/practice/practice_phase.js would send, one input at a time
// with the next `seq`, until the server answers `"ended": true`.
//   practice_control   wins the required games (shortest box paths) and
//                      then loses the required games (pushes the box into
//                      the nearest deadlock): control_player.hpp
//   practice_feedback  answers every item the way the server scores it
//                      (SfRA: reward iff the move is optimal; SfAA: an
//                      optimal move), wrong with a configurable error rate,
//                      until the server counts the required streak
// The requests go through the participant's own `call`, so the cookie and
// the transport are the participant's.

#include "learner/core/types.hpp"
#include "server/session/scheduler.hpp"
#include "server/simulate/in_process_api.hpp"
#include "server/simulate/sokoban_judge.hpp"

#include <boost/beast/http/verb.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace clicker::simulate {

using ApiCall = std::function<void(boost::beast::http::verb, const std::string& target, const nlohmann::json& body,
                                   std::function<void(ApiResponse)> then)>;

struct PracticeBehaviour {
    double error_rate = 0.1;        // practice_feedback: an answer is wrong
    double input_seconds_min = 0.5; // time before each move or answer
    double input_seconds_max = 2.0;
    double key_share = 0.5;         // inputs made with the keyboard, the rest with the buttons
    int max_inputs = 2000;          // a phase that has not ended by then is reported, not run forever
};

struct PracticeResult {
    int inputs = 0;      // moves or answers the server accepted
    std::string problem; // empty when the phase ended
};

class PracticeDriver : public std::enable_shared_from_this<PracticeDriver> {
public:
    // `done` runs once, on the scheduler, when the phase ended or could not go on.
    PracticeDriver(std::shared_ptr<session::Scheduler> scheduler, ApiCall call, PracticeBehaviour behaviour,
                   std::uint64_t seed, std::function<void(PracticeResult)> done);

    void start();

private:
    void on_view(const ApiResponse& r, const std::string& what);
    void next_input(const nlohmann::json& view);
    [[nodiscard]] std::optional<nlohmann::json> control_input(const nlohmann::json& view);
    [[nodiscard]] std::optional<nlohmann::json> feedback_input(const nlohmann::json& view);
    void send(const std::string& target, const nlohmann::json& body, int retries_left);
    void end(std::string problem = {});
    [[nodiscard]] double page_ms() const;

    std::shared_ptr<session::Scheduler> scheduler_;
    ApiCall call_;
    PracticeBehaviour behaviour_;
    learner::Rng rng_;
    std::function<void(PracticeResult)> done_;
    std::unique_ptr<session::Timer> timer_;
    session::SteadyTime opened_;
    std::optional<SokobanJudge> judge_; // the view's maze, scored as the server scores it
    std::int64_t seq_ = -1;
    PracticeResult result_;
};

} // namespace clicker::simulate
