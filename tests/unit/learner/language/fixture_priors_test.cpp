// The language model against the 2015 study logs: replaying the fixture
// sessions with PriorSource::language predicts every fresh episode's task
// prior with the model trained along the session as the 2015 agent trained
// it (empty start, a fresh model per session folder, learning once per run
// of a command from the run's final posterior, 10 EM rounds, pseudo-count 0.1).
#include "learner/language/language_model.hpp"
#include "support/fixture_sessions.hpp"
#include "learner/replay/session_replay.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace clicker::learner;
namespace fs = std::filesystem;

namespace {

struct Closeness {
    std::size_t predicted = 0;   // fresh episodes (a prior was computed)
    std::size_t within = 0;      // ... whose largest per-task difference is <= 0.01
    std::size_t informative = 0; // ... whose logged prior is > 0.01 away from the task model alone
    double mean_abs = 0.0;       // mean over them of the mean per-task |difference|
    double worst = 0.0;
};

Closeness closeness(const language::LanguageModelOptions& lm, bool learn_once_per_run = true)
{
    replay::ReplayOptions options;
    options.priors = replay::PriorSource::language;
    options.language = lm;
    options.learn_once_per_run = learn_once_per_run;
    Closeness c;
    const language::LanguageModel fresh;
    for (const fs::path& dir : clicker::testing::lambdas_session_dirs()) {
        const std::vector<replay::LoggedEpisode> episodes = replay::read_session(dir);
        const std::vector<replay::EpisodeReplay> replays = replay::replay_session(episodes, options);
        for (std::size_t e = 0; e < replays.size(); ++e) {
            if (!replays[e].prior_predicted) {
                continue;
            }
            ++c.predicted;
            c.within += replays[e].prior_max_deviation <= 0.01 ? 1 : 0;
            c.mean_abs += replays[e].prior_mean_abs_deviation;
            c.worst = std::max(c.worst, replays[e].prior_max_deviation);
            // How far the log is from a dog that learned nothing.
            const auto naive = fresh.prior(episodes[e].command, episodes[e].episode.states.front());
            const replay::BeliefLog& logged = episodes[e].task_beliefs;
            double far = 0.0;
            for (std::size_t k = 0; k < logged.names.size(); ++k) {
                for (const auto& tp : naive) {
                    if (tp.task == logged.names[k]) {
                        far = std::max(far, std::fabs(tp.probability - logged.blocks.front()[k]));
                    }
                }
            }
            c.informative += far > 0.01 ? 1 : 0;
        }
    }
    c.mean_abs /= static_cast<double>(c.predicted);
    return c;
}

} // namespace

// 19 of the 22 fixture episodes compute a prior (3 repeat the previous
// command); 5 of those logged priors are far from what an untrained dog
// would use. Every predicted prior is within 0.01 of the log (measured:
// worst 0.0043, mean absolute difference 0.0003).
TEST(FixturePriors, LanguageModelReproducesTheLoggedPriors)
{
    const Closeness c = closeness({});
    EXPECT_EQ(c.predicted, 19U);
    EXPECT_GE(c.informative, 5U);
    EXPECT_EQ(c.within, c.predicted) << "worst " << c.worst;
    EXPECT_LT(c.mean_abs, 0.001);
}

// The bound is one a misreading fails: with one EM round instead of ten, or
// a pseudo-count of 1, some logged priors are missed by more than 0.01.
TEST(FixturePriors, OtherEmSettingsMissTheLog)
{
    const Closeness one_round = closeness({1, 0.1, 5e-5, 12});
    EXPECT_LT(one_round.within, one_round.predicted);
    const Closeness heavy_prior = closeness({10, 1.0, 5e-5, 12});
    EXPECT_LT(heavy_prior.within, heavy_prior.predicted);
}

// Learning after every episode instead of once per run of a command (the
// README's misreading) breaks the priors after a repeated command.
TEST(FixturePriors, LearningAfterEveryEpisodeMissesTheLog)
{
    const Closeness every = closeness({}, false);
    EXPECT_EQ(every.predicted, 19U);
    EXPECT_LT(every.within, every.predicted) << "worst " << every.worst;
}
