#pragma once
// Tabular TAMER (Knox; learner-algorithms.md 3.3, BURLAP's Tamer.java): learn
// a model H(s, a) of the participant's reward and act greedily on it
// (gamma = 0, ties broken uniformly at random).
//
// Two ways to feed it; use one per session:
// - The timed API (record_action / record_press / advance) is full TAMER:
//   each action event (s, a, t_start, t_end) collects credit from every
//   press (h, t_h) by the delay model of credit.hpp; once no later press can
//   add credit (now >= t_end + delay.upper), its label h_e = sum h * c is
//   final and H(s,a) += alpha (h_e - H(s,a)), skipped when h_e == 0 (as the
//   code does: silence is not a label).
// - Learner::observe is the per-step form (BURLAP's TamerInfrequent): the
//   server has already attributed the press to the step, so the step is an
//   event with credit 1 from it: H(s,a) += alpha (f - H(s,a)) for f = +-1,
//   nothing without a press.
// Left out: BURLAP's "extrapolated transient update" of events still
// gathering credit; pending events affect choices only once final.

#include "learner/baselines/credit.hpp"
#include "learner/core/learner.hpp"
#include "learner/core/types.hpp"
#include "learner/shaping/action_table.hpp"

#include <Eigen/Core>

#include <deque>
#include <limits>

namespace clicker::learner::baselines {

struct TamerConfig {
    double alpha = 0.2; // the tabular TAMER step size of rtloftin/SABL (learner-algorithms.md 3.2)
    UniformDelay delay{};
};

class Tamer final : public Learner {
public:
    // Throws std::invalid_argument for alpha outside (0, 1] or a bad delay.
    Tamer(shaping::ActionTable actions, TamerConfig config, Rng rng);

    [[nodiscard]] std::size_t num_actions() const override { return actions_.num_actions(); }
    // argmax_a H(s, a) over the applicable actions, ties uniformly at random.
    ActionId choose_action(StateId s) override;
    void observe(const Transition& step, const HumanInput& input) override;
    // Uniform over the greedy set of H(s, .), the distribution of choose_action.
    [[nodiscard]] Eigen::VectorXd action_distribution(StateId s) const override;

    // An action shown from t_start to t_end (seconds on any clock shared with
    // the presses). Events are recorded in order and do not overlap: throws
    // std::invalid_argument if t_end < t_start, t_start is before the
    // previous event's t_end, or a is not applicable in s.
    void record_action(StateId s, ActionId a, double t_start, double t_end);
    // A press of signed value h (+1 reward, -1 punish) at t. A press older
    // than an already final event's window is not applied to it.
    void record_press(double h, double t);
    void record_press(Feedback f, double t);
    // Finalises, in order, every event that can gain no more credit at time
    // now; returns how many. Call it once every press up to now is recorded.
    std::size_t advance(double now);
    // Finalises every pending event with the presses recorded so far (end of
    // an episode or of the session); returns how many.
    std::size_t flush();

    [[nodiscard]] std::size_t pending_events() const { return events_.size(); }
    [[nodiscard]] std::size_t pending_presses() const { return presses_.size(); }
    // Throws std::invalid_argument out of range.
    [[nodiscard]] double h(StateId s, ActionId a) const;
    [[nodiscard]] const Eigen::MatrixXd& h_table() const { return h_; }
    [[nodiscard]] const TamerConfig& config() const { return config_; }

private:
    struct Event {
        StateId state;
        ActionId action;
        double t_start;
        double t_end;
    };
    struct Press {
        double h;
        double t;
    };

    void finalise(const Event& e);
    void update(StateId s, ActionId a, double label);
    void drop_spent_presses();

    shaping::ActionTable actions_;
    TamerConfig config_;
    Rng rng_;
    Eigen::MatrixXd h_;
    std::deque<Event> events_;
    std::deque<Press> presses_;
    double last_end_ = -std::numeric_limits<double>::infinity();
};

} // namespace clicker::learner::baselines
