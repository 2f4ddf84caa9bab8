// Q-shaping wired to the study maze the way a session runs it: terminal
// states offer only exit, episodes restart from the paper's start
// distribution, and an oracle trainer gives SfAA input.

#include "learner/shaping/q_shaping.hpp"
#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"

#include <gtest/gtest.h>

using namespace clicker::learner;
using namespace clicker::learner::sokoban;

TEST(QShapingSokoban, OracleActionAssignmentTeachesTheMaze)
{
    const World w(raza_layout());
    shaping::QShaping q(shaping::ActionTable(applicable_table(w), World::num_actions()),
                        shaping::QShapingConfig{shaping::Mode::sfaa, 0.1, 0.9, 0.5}, Rng(1));
    Rng env(2);
    StateId s = w.sample_start(env);
    int exits = 0;
    int wins = 0;
    for (int t = 0; t < 3000; ++t) {
        const ActionId a = q.choose_action(s);
        ASSERT_EQ(w.is_terminal(s), a == action::exit);
        HumanInput in;
        if (!w.is_terminal(s))
            in.suggested_action = w.optimal_actions(s).front();
        const Transition step = w.step(s, a);
        q.observe(step, in);
        if (step.terminal) {
            ++exits;
            wins += step.reward > 0.0 ? 1 : 0;
            s = w.sample_start(env);
        } else {
            s = step.next_state;
        }
    }
    EXPECT_GT(exits, 0);
    EXPECT_GT(wins, 0);
    // Exits were learned with the sign of their payoff.
    for (StateId t = 0; t < w.num_states(); ++t) {
        if (w.status(t) == Status::win && q.visited(t)) {
            EXPECT_GT(q.q(t, action::exit), 0.0);
        }
        if (w.status(t) == Status::loss && q.visited(t)) {
            EXPECT_LT(q.q(t, action::exit), 0.0);
        }
    }
    // The greedy action is optimal in most states the agent saw.
    int seen = 0;
    int right = 0;
    for (StateId t = 0; t < w.num_states(); ++t) {
        if (w.is_terminal(t) || !q.visited(t))
            continue;
        ++seen;
        const std::vector<ActionId> best =
            q.actions().argmax(t, q.q_table().row(static_cast<Eigen::Index>(t)).transpose());
        right += best.size() == 1 && w.is_optimal(t, best.front()) ? 1 : 0;
    }
    ASSERT_GT(seen, 100);
    EXPECT_GT(static_cast<double>(right) / seen, 0.85) << right << " of " << seen;
}
