// GoalSabl against the July-2015 AMT logs (tests/fixtures/lambdas-2015).
// Which actions the 2015 planner counted as right is H2's replay's business;
// here every combination of right/wrong labels is tried at every step, and
// the test asks that the logged beliefs be reachable by GoalSabl::update
// from the logged priors (with the carry-over rule of the fixtures README).
// That checks the likelihoods, the joint update and its order of operations
// against the Java, independently of any planner.

#include "learner/sabl/goal_sabl.hpp"
#include "support/read_text.hpp"
#include "learner/sabl/strategy_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace clicker::learner::sabl {
namespace {

namespace fs = std::filesystem;

const fs::path sessions_dir = fs::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions";

// A policy whose verdict is set from outside before each update.
class LabelPolicy final : public TaskPolicy {
public:
    Eigen::VectorXd distribution(StateId) override { return Eigen::VectorXd::Constant(1, 1.0); }
    bool is_right(StateId, ActionId) override { return right; }
    ActionId act(StateId, Rng&) override { return 0; }
    bool right = false;
};

struct Block {
    std::vector<double> p;
    std::vector<std::string> names;
};

std::vector<Block> read_blocks(const fs::path& p)
{
    std::vector<Block> blocks(1);
    std::istringstream in(clicker::testing::read_text(p));
    std::string line;
    while (std::getline(in, line)) {
        if (line == "##") {
            blocks.emplace_back();
            continue;
        }
        if (line.empty()) {
            continue;
        }
        const auto space = line.find(' ');
        blocks.back().p.push_back(std::stod(line.substr(0, space)));
        blocks.back().names.push_back(line.substr(space + 1));
    }
    return blocks;
}

// The reward of each step: after every "#ES#" an action line and a reward line
// (the last "#ES#" is empty).
std::vector<Feedback> read_rewards(const fs::path& p)
{
    std::vector<Feedback> rewards;
    std::istringstream in(clicker::testing::read_text(p));
    std::string line;
    while (std::getline(in, line)) {
        if (line != "#ES#") {
            continue;
        }
        std::string action;
        std::string reward;
        if (!std::getline(in, action) || action.empty() || !std::getline(in, reward)) {
            break;
        }
        const double r = std::stod(reward);
        rewards.push_back(r > 0 ? Feedback::reward : (r < 0 ? Feedback::punish : Feedback::none));
    }
    return rewards;
}

Eigen::VectorXd to_vec(const std::vector<double>& xs)
{
    return Eigen::Map<const Eigen::VectorXd>(xs.data(), static_cast<Eigen::Index>(xs.size()));
}

double max_diff(const Eigen::VectorXd& a, const std::vector<double>& b)
{
    return (a - to_vec(b)).cwiseAbs().maxCoeff();
}

StrategySet strategies_named(const std::vector<std::string>& names, const std::vector<double>& prior)
{
    const StrategySet all = default_2015_strategies();
    StrategySet s;
    for (const auto& n : names) {
        s.strategies.push_back(all.strategies[all.index_of(n)]);
    }
    s.prior = to_vec(prior);
    return s;
}

struct EpisodeResult {
    std::size_t steps = 0;
    double worst = 0.0; // largest deviation of the closest candidate over all blocks
    bool reachable = true;
};

TEST(LoggedBeliefs, WorkedExampleIsBitExact)
{
    const fs::path dir = sessions_dir / "15528aafee6da9_1";
    const std::vector<Block> tb = read_blocks(dir / "beliefs000.tbeliefs");
    const std::vector<Block> sb = read_blocks(dir / "beliefs000.sbeliefs");
    ASSERT_EQ(tb.size(), 3u);
    auto room1 = std::make_shared<LabelPolicy>();
    auto room0 = std::make_shared<LabelPolicy>();
    GoalSabl g(TaskPolicies{room1, room0}, tb[0].names, to_vec(tb[0].p), strategies_named(sb[0].names, sb[0].p), 1,
               Rng(0));
    room1->right = room0->right = true; // step 1: north, silence, right for both
    g.update(0, 0, Feedback::none);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(g.task_marginal()(static_cast<Eigen::Index>(i)), tb[1].p[i]); // 0.4999999999999999
    }
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(g.strategy_marginal()(static_cast<Eigen::Index>(k)), sb[1].p[k]); // 0.3067484662576686 ...
    }
    room0->right = false; // step 2: east, silence, right only for the blue room
    g.update(0, 0, Feedback::none);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(g.task_marginal()(static_cast<Eigen::Index>(i)), tb[2].p[i]); // 0.4998436278342454
    }
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_EQ(g.strategy_marginal()(static_cast<Eigen::Index>(k)), sb[2].p[k]);
    }
}

TEST(LoggedBeliefs, EveryLoggedStepIsReachable)
{
    ASSERT_TRUE(fs::exists(sessions_dir)) << sessions_dir;
    std::vector<fs::path> sessions;
    for (const auto& e : fs::directory_iterator(sessions_dir)) {
        sessions.push_back(e.path());
    }
    std::sort(sessions.begin(), sessions.end());
    ASSERT_EQ(sessions.size(), 5u);

    std::size_t episodes = 0;
    std::size_t steps = 0;
    double worst = 0.0;
    for (const fs::path& dir : sessions) {
        std::string last_command;
        std::size_t last_strategy_count = 0;
        std::vector<Eigen::MatrixXd> carried;
        for (int ep = 0;; ++ep) {
            char num[16];
            std::snprintf(num, sizeof num, "%03d", ep);
            const fs::path tpath = dir / (std::string("beliefs") + num + ".tbeliefs");
            if (!fs::exists(tpath)) {
                break;
            }
            ++episodes;
            const std::vector<Block> tb = read_blocks(tpath);
            const std::vector<Block> sb = read_blocks(dir / (std::string("beliefs") + num + ".sbeliefs"));
            const std::vector<Feedback> rewards = read_rewards(dir / (std::string("episode") + num + ".episode"));
            const std::string command = clicker::testing::read_text(dir / (std::string("commands") + num + ".commands"));
            ASSERT_EQ(tb.size(), rewards.size() + 1) << dir << " episode " << ep;
            ASSERT_EQ(sb.size(), tb.size());

            const std::size_t n_tasks = tb[0].p.size();
            TaskPolicies policies;
            std::vector<std::shared_ptr<LabelPolicy>> labels;
            for (std::size_t t = 0; t < n_tasks; ++t) {
                labels.push_back(std::make_shared<LabelPolicy>());
                policies.push_back(labels.back());
            }
            GoalSabl g(policies, tb[0].names, to_vec(tb[0].p), strategies_named(sb[0].names, sb[0].p), 1, Rng(0));

            // Carry-over: a repeated command keeps the joint (unless a
            // strategy was dropped in between); otherwise the product of block 0.
            std::vector<Eigen::MatrixXd> beam;
            const bool repeated = command == last_command && sb[0].p.size() == last_strategy_count;
            if (repeated) {
                beam = carried;
            } else {
                beam.push_back(g.joint());
            }
            double ep_worst = 0.0;
            for (std::size_t i = 0; i <= rewards.size(); ++i) {
                if (i > 0) {
                    std::vector<Eigen::MatrixXd> next;
                    for (const Eigen::MatrixXd& joint : beam) {
                        for (std::size_t combo = 0; combo < (std::size_t{1} << n_tasks); ++combo) {
                            for (std::size_t t = 0; t < n_tasks; ++t) {
                                labels[t]->right = ((combo >> t) & 1U) != 0;
                            }
                            g.set_joint(joint);
                            g.update(0, 0, rewards[i - 1]);
                            const double d = std::max(max_diff(g.task_marginal(), tb[i].p),
                                                      max_diff(g.strategy_marginal(), sb[i].p));
                            if (d > 1e-12) {
                                continue;
                            }
                            const bool seen = std::any_of(next.begin(), next.end(), [&](const Eigen::MatrixXd& m) {
                                return (m - g.joint()).cwiseAbs().maxCoeff() == 0.0;
                            });
                            if (!seen && next.size() < 64) {
                                next.push_back(g.joint());
                            }
                        }
                    }
                    beam = std::move(next);
                }
                ASSERT_FALSE(beam.empty()) << dir << " episode " << ep << ": block " << i << " is not reachable";
                double best = 1.0;
                for (const Eigen::MatrixXd& joint : beam) {
                    g.set_joint(joint);
                    best = std::min(best, std::max(max_diff(g.task_marginal(), tb[i].p),
                                                   max_diff(g.strategy_marginal(), sb[i].p)));
                }
                ep_worst = std::max(ep_worst, best);
            }
            steps += rewards.size();
            worst = std::max(worst, ep_worst);
            carried = beam;
            last_command = command;
            last_strategy_count = sb[0].p.size();
        }
    }
    EXPECT_EQ(episodes, 22u);
    RecordProperty("steps", static_cast<int>(steps));
    std::ostringstream w;
    w << worst;
    RecordProperty("worst_deviation", w.str());
    // The Java order of operations gives the logged doubles to the last ulps.
    // The few ulps that remain (at most 4.5e-15 here) come from rebuilding a
    // fresh episode's joint from its logged block-0 marginals: the raw
    // priors the Java multiplied are not in the logs.
    EXPECT_LT(worst, 1e-14) << "over " << steps << " steps";
}

} // namespace
} // namespace clicker::learner::sabl
