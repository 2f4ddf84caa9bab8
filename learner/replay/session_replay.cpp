#include "learner/replay/session_replay.hpp"

#include "learner/burlap2015/burlap2015_task_policy.hpp"
#include "learner/burlap2015/plan_key.hpp"
#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/goal_task.hpp"
#include "learner/cleanup/state_space.hpp"
#include "learner/sabl/goal_sabl.hpp"
#include "learner/sabl/strategy_set.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>

namespace clicker::learner::replay {

namespace {

using Eigen::Index;

cleanup::Positions positions_of(const cleanup::Layout& state)
{
    cleanup::Positions p;
    p.agent_x = state.agent.x;
    p.agent_y = state.agent.y;
    p.direction = state.agent.direction;
    for (const cleanup::Block& b : state.blocks) {
        p.block_x.push_back(b.x);
        p.block_y.push_back(b.y);
    }
    return p;
}

Feedback feedback_of(double reward)
{
    if (reward > 0.0) {
        return Feedback::reward;
    }
    if (reward < 0.0) {
        return Feedback::punish;
    }
    return Feedback::none;
}

std::vector<double> to_vector(const Eigen::VectorXd& v)
{
    return {v.data(), v.data() + v.size()};
}

Eigen::VectorXd to_eigen(const std::vector<double>& v)
{
    Eigen::VectorXd out(static_cast<Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
        out(static_cast<Index>(i)) = v[i];
    }
    return out;
}

std::vector<std::string> strategy_names(const std::vector<FeedbackStrategy>& strategies)
{
    std::vector<std::string> names;
    for (const FeedbackStrategy& k : strategies) {
        names.push_back(k.name);
    }
    return names;
}

// The strategies of the study, in the logged order, with the logged prior.
sabl::StrategySet logged_strategies(const BeliefLog& log)
{
    const sabl::StrategySet all = sabl::default_2015_strategies();
    sabl::StrategySet set;
    for (const std::string& name : log.names) {
        set.strategies.push_back(all.strategies[all.index_of(name)]);
    }
    set.prior = to_eigen(log.blocks.front());
    return set;
}

// max |a - b| over names present in both, infinity if the name lists differ.
double chain_deviation(const std::vector<std::string>& names, const Eigen::VectorXd& predicted,
                       const std::vector<std::string>& logged_names, const std::vector<double>& logged)
{
    if (names != logged_names) {
        return std::numeric_limits<double>::infinity();
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < logged.size(); ++k) {
        worst = std::max(worst, std::fabs(predicted(static_cast<Index>(k)) - logged[k]));
    }
    return worst;
}

double deviation(const BeliefLog& a, const BeliefLog& b)
{
    if (a.names != b.names || a.blocks.size() != b.blocks.size()) {
        return std::numeric_limits<double>::infinity();
    }
    return max_abs_difference(a, b);
}

std::optional<std::size_t> first_bad(const BeliefLog& a, const BeliefLog& b, double tolerance)
{
    if (a.names != b.names) {
        return 0;
    }
    const std::size_t n = std::min(a.blocks.size(), b.blocks.size());
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < a.blocks[i].size(); ++j) {
            if (!(std::fabs(a.blocks[i][j] - b.blocks[i][j]) <= tolerance)) {
                return i;
            }
        }
    }
    if (a.blocks.size() != b.blocks.size()) {
        return n;
    }
    return std::nullopt;
}

// The saved full distribution restricted to `names`, divided by its sum
// (CommandsTrainingInterface2.renormalized).
Eigen::VectorXd renormalised(const sabl::StrategySet& full, const std::vector<std::string>& names)
{
    Eigen::VectorXd out(static_cast<Index>(names.size()));
    double sum = 0.0;
    for (std::size_t j = 0; j < names.size(); ++j) {
        out(static_cast<Index>(j)) = full.prior(static_cast<Index>(full.index_of(names[j])));
        sum += out(static_cast<Index>(j));
    }
    for (Index j = 0; j < out.size(); ++j) {
        out(j) = out(j) / sum;
    }
    return out;
}

// The first index of the largest entry.
std::size_t first_argmax(const Eigen::VectorXd& v)
{
    std::size_t best = 0;
    for (Index i = 1; i < v.size(); ++i) {
        if (v(i) > v(static_cast<Index>(best))) {
            best = static_cast<std::size_t>(i);
        }
    }
    return best;
}

// What the agent's world looked like for one command: the state space its
// task policies index, and the planner's world.
struct Context {
    std::shared_ptr<const cleanup::StateSpace> space;
    std::shared_ptr<const cleanup::CleanupWorld> planner_world;
};

Context make_context(const cleanup::Layout& start)
{
    Context c;
    auto world = cleanup::CleanupWorld(start);
    c.planner_world = burlap2015::planning_world(world);
    c.space = std::make_shared<const cleanup::StateSpace>(std::move(world));
    return c;
}

// The language model's prior in the order of the logged task names.
std::vector<double> prior_in_log_order(const std::vector<language::TaskProbability>& prior,
                                       const std::vector<std::string>& names)
{
    if (prior.size() != names.size()) {
        throw std::invalid_argument("replay: the language model's tasks differ from the logged ones");
    }
    std::vector<double> out;
    for (const std::string& name : names) {
        const auto it = std::find_if(prior.begin(), prior.end(),
                                     [&](const language::TaskProbability& tp) { return tp.task == name; });
        if (it == prior.end()) {
            throw std::invalid_argument("replay: the language model has no task '" + name + "'");
        }
        out.push_back(it->probability);
    }
    return out;
}

StateId state_id(const Context& c, const cleanup::Layout& state)
{
    const auto id = c.space->find(positions_of(state));
    if (!id) {
        throw std::invalid_argument("replay: a logged state is not reachable from the episode's start");
    }
    return *id;
}

} // namespace

std::vector<EpisodeReplay> replay_session(const std::vector<LoggedEpisode>& episodes, const ReplayOptions& options)
{
    const double tolerance = options.tolerance;
    std::vector<EpisodeReplay> out;
    std::unique_ptr<sabl::GoalSabl> agent;
    Context context;
    std::string last_command;
    std::optional<burlap2015::PlanKey> last_start;
    std::optional<sabl::StrategySet> saved_full; // the distribution saved when a strategy was dropped
    language::LanguageModel language_model(options.language);
    std::optional<cleanup::Layout> run_start; // start state of the current run of one command

    for (const LoggedEpisode& e : episodes) {
        const cleanup::Layout& start = e.episode.states.front();
        if (e.task_beliefs.blocks.empty() || e.strategy_beliefs.blocks.empty()) {
            throw std::invalid_argument("replay: an episode without logged priors");
        }
        EpisodeReplay r;
        const burlap2015::PlanKey start_key = burlap2015::plan_key(positions_of(start));
        r.carried_over = agent && last_start && *last_start == start_key && last_command == e.command;

        // The language model learns when a run of one command ends (the
        // 2015 agent's "Finish Training" at the end of the run), from the
        // run's final task posterior, before the next command's prior.
        if (options.priors == PriorSource::language && agent && run_start &&
            (!r.carried_over || !options.learn_once_per_run)) {
            std::vector<language::TaskProbability> posterior;
            const Eigen::VectorXd marginal = agent->task_marginal();
            for (std::size_t k = 0; k < agent->task_names().size(); ++k) {
                posterior.push_back({agent->task_names()[k], marginal(static_cast<Index>(k))});
            }
            language_model.learn(last_command, *run_start, posterior);
        }

        // The strategy prior the chain rule predicts, for the diagnostic.
        Eigen::VectorXd predicted;
        std::vector<std::string> predicted_names;
        if (!agent) {
            const sabl::StrategySet d = sabl::default_2015_strategies();
            predicted = d.prior;
            predicted_names = strategy_names(d.strategies);
        } else {
            predicted = agent->strategy_marginal();
            predicted_names = strategy_names(agent->strategies());
        }

        // The marginals the agent stores next to its joint: the 2015 code kept
        // the priors as given (not re-summed from the joint) until the first
        // update; they are what block 0 logs and what picks the first action.
        Eigen::VectorXd stored_tasks;
        Eigen::VectorXd stored_strategies;
        if (r.carried_over) {
            // Keep joint and policies; a strategy missing from the log was dropped now.
            if (agent->task_names() != e.task_beliefs.names) {
                throw std::invalid_argument("replay: a repeated command logged other task names");
            }
            stored_tasks = agent->task_marginal();
            const std::vector<std::string> current = strategy_names(agent->strategies());
            if (current != e.strategy_beliefs.names) {
                for (const std::string& name : current) {
                    if (std::find(e.strategy_beliefs.names.begin(), e.strategy_beliefs.names.end(), name) ==
                        e.strategy_beliefs.names.end()) {
                        sabl::StrategySet before = agent->drop_strategy(name);
                        if (!saved_full) {
                            saved_full = std::move(before);
                        }
                        r.dropped_strategy = true;
                    }
                }
                if (strategy_names(agent->strategies()) != e.strategy_beliefs.names) {
                    throw std::invalid_argument("replay: a repeated command changed the strategies other than by a drop");
                }
            }
            if (r.dropped_strategy) {
                stored_strategies = renormalised(*saved_full, strategy_names(agent->strategies()));
                predicted = stored_strategies;
                predicted_names = strategy_names(agent->strategies());
            } else {
                stored_strategies = agent->strategy_marginal();
            }
            if (!options.keep_joint) {
                stored_tasks = to_eigen(e.task_beliefs.blocks.front());
                stored_strategies = to_eigen(e.strategy_beliefs.blocks.front());
                agent->reset(stored_tasks, stored_strategies);
            }
            if (!options.keep_policies) {
                sabl::TaskPolicies policies;
                for (const std::string& name : e.task_beliefs.names) {
                    policies.push_back(std::make_shared<burlap2015::Burlap2015TaskPolicy>(
                        context.space, context.planner_world, cleanup::GoalTask::parse(start, name),
                        state_id(context, start)));
                }
                const Eigen::MatrixXd joint = agent->joint();
                agent->set_tasks(std::move(policies), e.task_beliefs.names, stored_tasks, stored_strategies);
                agent->set_joint(joint);
            }
        } else {
            if (saved_full && strategy_names(saved_full->strategies) == e.strategy_beliefs.names) {
                predicted = saved_full->prior; // the dropped strategy comes back
                predicted_names = strategy_names(saved_full->strategies);
                saved_full.reset();
            }
            context = make_context(start);
            const StateId s0 = context.space->start();
            sabl::TaskPolicies policies;
            for (const std::string& name : e.task_beliefs.names) {
                policies.push_back(std::make_shared<burlap2015::Burlap2015TaskPolicy>(
                    context.space, context.planner_world, cleanup::GoalTask::parse(start, name), s0));
            }
            if (options.priors == PriorSource::language) {
                const std::vector<double> predicted_prior =
                    prior_in_log_order(language_model.prior(e.command, start), e.task_beliefs.names);
                const std::vector<double>& logged = e.task_beliefs.blocks.front();
                double sum_abs = 0.0;
                for (std::size_t k = 0; k < predicted_prior.size(); ++k) {
                    const double d = std::fabs(predicted_prior[k] - logged[k]);
                    r.prior_max_deviation = std::max(r.prior_max_deviation, d);
                    sum_abs += d;
                }
                r.prior_mean_abs_deviation = sum_abs / static_cast<double>(predicted_prior.size());
                r.prior_predicted = true;
                stored_tasks = to_eigen(predicted_prior);
            } else {
                stored_tasks = to_eigen(e.task_beliefs.blocks.front());
            }
            run_start = start;
            stored_strategies = to_eigen(e.strategy_beliefs.blocks.front());
            agent = std::make_unique<sabl::GoalSabl>(std::move(policies), e.task_beliefs.names, stored_tasks,
                                                     logged_strategies(e.strategy_beliefs), cleanup::num_actions,
                                                     Rng{0});
        }
        r.strategy_prior_chain_deviation =
            chain_deviation(predicted_names, predicted, e.strategy_beliefs.names, e.strategy_beliefs.blocks.front());

        r.task_beliefs.names = agent->task_names();
        r.strategy_beliefs.names = strategy_names(agent->strategies());
        r.task_beliefs.blocks.push_back(to_vector(stored_tasks));
        r.strategy_beliefs.blocks.push_back(to_vector(stored_strategies));

        const EpisodeLog& log = e.episode;
        for (std::size_t i = 0; i < log.actions.size(); ++i) {
            const StateId s = state_id(context, log.states[i]);
            const auto a = cleanup::parse_action(log.actions[i]);
            if (!a) {
                throw std::invalid_argument("replay: unknown action '" + log.actions[i] + "'");
            }
            Rng unused{0};
            if (agent->policies()[first_argmax(stored_tasks)]->act(s, unused) == *a) {
                ++r.agent_action_matches;
            } else {
                r.agent_action_mismatches.push_back(i);
            }
            if (context.space->next(s, *a) != state_id(context, log.states[i + 1])) {
                r.transition_mismatches.push_back(i);
            }
            agent->update(s, *a, feedback_of(log.rewards[i]));
            stored_tasks = agent->task_marginal();
            stored_strategies = agent->strategy_marginal();
            r.task_beliefs.blocks.push_back(to_vector(stored_tasks));
            r.strategy_beliefs.blocks.push_back(to_vector(stored_strategies));
        }
        r.steps = log.actions.size();

        r.max_task_deviation = deviation(r.task_beliefs, e.task_beliefs);
        r.max_strategy_deviation = deviation(r.strategy_beliefs, e.strategy_beliefs);
        const auto bad_t = first_bad(r.task_beliefs, e.task_beliefs, tolerance);
        const auto bad_s = first_bad(r.strategy_beliefs, e.strategy_beliefs, tolerance);
        if (bad_t || bad_s) {
            r.first_bad_block = std::min(bad_t.value_or(std::numeric_limits<std::size_t>::max()),
                                         bad_s.value_or(std::numeric_limits<std::size_t>::max()));
        }
        r.reproduced = !r.first_bad_block && r.max_task_deviation <= tolerance && r.max_strategy_deviation <= tolerance;

        last_command = e.command;
        last_start = start_key;
        out.push_back(std::move(r));
    }
    return out;
}

std::string belief_file_stem(std::size_t episode)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "beliefs%03zu", episode);
    return buf;
}

namespace {

std::string numbered(const char* stem, std::size_t i, const char* ext)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%03zu.%s", stem, i, ext);
    return buf;
}

std::ifstream open_or_throw(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        throw std::invalid_argument("cannot read " + p.string());
    }
    return in;
}

} // namespace

void write_replay(const std::filesystem::path& out_dir, const std::vector<EpisodeReplay>& replays)
{
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) {
        throw std::runtime_error("cannot create " + out_dir.string() + ": " + ec.message());
    }
    for (std::size_t i = 0; i < replays.size(); ++i) {
        const std::pair<const char*, const BeliefLog*> files[] = {{"tbeliefs", &replays[i].task_beliefs},
                                                                  {"sbeliefs", &replays[i].strategy_beliefs}};
        for (const auto& [ext, log] : files) {
            const std::filesystem::path p = out_dir / numbered("beliefs", i, ext);
            std::ofstream out(p, std::ios::binary | std::ios::trunc);
            out << format_belief_log(*log);
            out.close();
            if (!out) {
                throw std::runtime_error("cannot write " + p.string());
            }
        }
    }
}

std::vector<LoggedEpisode> read_session(const std::filesystem::path& dir)
{
    std::vector<LoggedEpisode> episodes;
    for (std::size_t i = 0;; ++i) {
        const std::filesystem::path ep = dir / numbered("episode", i, "episode");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(ep, ec)) {
            break;
        }
        LoggedEpisode e;
        auto ep_in = open_or_throw(ep);
        e.episode = read_episode_log(ep_in);
        auto cmd_in = open_or_throw(dir / numbered("commands", i, "commands"));
        e.command = read_command(cmd_in);
        auto t_in = open_or_throw(dir / numbered("beliefs", i, "tbeliefs"));
        e.task_beliefs = read_belief_log(t_in);
        auto s_in = open_or_throw(dir / numbered("beliefs", i, "sbeliefs"));
        e.strategy_beliefs = read_belief_log(s_in);
        episodes.push_back(std::move(e));
    }
    if (episodes.empty()) {
        throw std::invalid_argument("no episode000.episode in " + dir.string());
    }
    return episodes;
}

} // namespace clicker::learner::replay
