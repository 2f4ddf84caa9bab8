// The simulated trainers' settings: the documented defaults, overrides from
// JSON, and one clear message per bad field.
#include "server/simulate/simulation_config.hpp"

#include <gtest/gtest.h>

using clicker::simulate::apply_trainer_json;
using clicker::simulate::default_trainers;
using nlohmann::json;

TEST(SimulationConfig, DefaultsAreThe2015StrategiesAndTheGammaDelay)
{
    const auto t = default_trainers();
    ASSERT_EQ(t.strategies.size(), 3u);
    EXPECT_EQ(t.strategies[1].strategy.name, "R+/P-");
    EXPECT_DOUBLE_EQ(t.strategies[1].strategy.mu_minus, 0.85);
    EXPECT_DOUBLE_EQ(t.strategies[1].weight, 0.36);
    EXPECT_EQ(t.delay.distribution, "gamma");
    EXPECT_DOUBLE_EQ(t.delay.shape * t.delay.scale, 0.56); // mean 0.56 s
    EXPECT_DOUBLE_EQ(t.delay.low, 0.2);
    EXPECT_DOUBLE_EQ(t.delay.high, 2.0);
}

TEST(SimulationConfig, JsonOverridesOnlyTheFieldsItNames)
{
    auto t = default_trainers();
    const auto error = apply_trainer_json(json::parse(R"({
        "strategies": [{"name": "eager", "mu_plus": 0.1, "mu_minus": 0.2, "epsilon": 0.05, "weight": 2}],
        "delay": {"distribution": "uniform", "low": 0.3, "high": 0.9},
        "verification_pass": 1, "verification_attention": 0.8, "patience_steps": 40, "page_seconds": [1, 2]})"),
                                          t);
    ASSERT_EQ(error, "");
    ASSERT_EQ(t.strategies.size(), 1u);
    EXPECT_DOUBLE_EQ(t.strategies[0].strategy.mu_plus, 0.1);
    EXPECT_DOUBLE_EQ(t.strategies[0].weight, 2.0);
    EXPECT_EQ(t.delay.distribution, "uniform");
    EXPECT_DOUBLE_EQ(t.delay.high, 0.9);
    EXPECT_DOUBLE_EQ(t.verification_pass, 1.0);
    EXPECT_DOUBLE_EQ(t.verification_attention, 0.8);
    EXPECT_EQ(t.patience_steps, 40);
    EXPECT_DOUBLE_EQ(t.page_seconds_max, 2.0);
    EXPECT_DOUBLE_EQ(t.screening_pass, 0.97); // untouched
    EXPECT_DOUBLE_EQ(default_trainers().verification_attention, 0.0); // off: as in training
}

TEST(SimulationConfig, EachBadFieldIsNamed)
{
    auto t = default_trainers();
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"screening_pass": 1.5})"), t),
              "screening_pass: expected a probability from 0 to 1");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"patience": 3})"), t), "patience: unknown field");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"verification_attention": 2})"), t),
              "verification_attention: expected a probability from 0 to 1");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"strategies": [{"name": "x", "epsilon": -1}]})"), t),
              "strategies/0/epsilon: expected a probability from 0 to 1");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"delay": {"low": 2, "high": 1}})"), t), "delay: low must not exceed high");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"page_seconds": [5, 1]})"), t), "page_seconds: expected [min, max] seconds");
    EXPECT_EQ(apply_trainer_json(json::parse("[]"), t), "expected a JSON object");
}

TEST(SimulationConfig, ChaseAndActionAssignmentSettingsHaveDefaultsAndAreChecked)
{
    auto t = default_trainers();
    EXPECT_EQ(t.finish_after_correct_steps, 10);
    EXPECT_DOUBLE_EQ(t.action_assignment.error_rate, 0.1);
    EXPECT_DOUBLE_EQ(t.action_assignment.suggest_rate, 0.8);
    EXPECT_DOUBLE_EQ(t.action_assignment.practice_error_rate, 0.1);
    ASSERT_EQ(apply_trainer_json(json::parse(R"({"finish_after_correct_steps": 6,
        "action_assignment": {"error_rate": 0.3, "suggest_rate": 1, "input_seconds": [0.1, 0.4]}})"),
                                 t),
              "");
    EXPECT_EQ(t.finish_after_correct_steps, 6);
    EXPECT_DOUBLE_EQ(t.action_assignment.error_rate, 0.3);
    EXPECT_DOUBLE_EQ(t.action_assignment.suggest_rate, 1.0);
    EXPECT_DOUBLE_EQ(t.action_assignment.input_seconds_max, 0.4);
    EXPECT_DOUBLE_EQ(t.action_assignment.practice_error_rate, 0.1); // untouched

    EXPECT_EQ(apply_trainer_json(json::parse(R"({"finish_after_correct_steps": 0})"), t),
              "finish_after_correct_steps: expected a whole number from 1 to 1000");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"action_assignment": {"error": 0.2}})"), t),
              "action_assignment/error: unknown field");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"action_assignment": {"suggest_rate": 2}})"), t),
              "action_assignment/suggest_rate: expected a probability from 0 to 1");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"action_assignment": {"practice_error_rate": 1}})"), t),
              "action_assignment/practice_error_rate: must be below 1, or the practice can never be passed");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"action_assignment": [0.1]})"), t),
              "action_assignment: expected {error_rate, suggest_rate, practice_error_rate, input_seconds}");
}

// A population (docs/SIMULATE.md, "Trainer populations") is read with every
// field, and a bad field is named with its path.
TEST(SimulationConfig, PopulationsAreReadAndBadFieldsNamed)
{
    auto t = default_trainers();
    const auto j = nlohmann::json::parse(R"({
      "population": {
        "types": [{"name": "R+/P-", "class": "R+/P-", "share": 2, "reward": {"mean": 0.8, "sd": 0.1}, "punish": 0.1},
                  {"name": "quiet", "reward": 0.05}],
        "epsilon": {"mean": 0.085, "sd": 0.05},
        "silent": {"share": 0.05, "factor": 0.02},
        "delay": {"shape": 2, "mean_seconds": [0.54, 1.09], "clip": [0.2, 2]},
        "speed": {"fast_ms": 500, "slow_ms": 2000, "fast_factor": 0.8},
        "switches": {"rows": {"R+/P-": {"R+/P+": 10, "R+/P-": 52}}, "after_steps": [10, 60]},
        "action_assignment": {"correctness_gain": 0.067}
      },
      "compare": [{"kind": "trainer_error", "value": 0.085}]
    })");
    ASSERT_EQ(clicker::simulate::apply_trainer_json(j, t), "");
    ASSERT_TRUE(t.population);
    const auto& p = *t.population;
    ASSERT_EQ(p.types.size(), 2u);
    EXPECT_EQ(p.types[0].strategy_class, "R+/P-");
    EXPECT_DOUBLE_EQ(p.types[0].share, 2.0);
    EXPECT_DOUBLE_EQ(p.types[0].punish->mean, 0.1);
    EXPECT_FALSE(p.types[1].punish); // the same chance as reward
    EXPECT_DOUBLE_EQ(*p.delay.mean_max, 1.09);
    EXPECT_DOUBLE_EQ(p.speed.fast_factor, 0.8);
    EXPECT_DOUBLE_EQ(p.drift.rows.at("R+/P-").at("R+/P+"), 10.0);
    EXPECT_DOUBLE_EQ(p.action_assignment->correctness_gain, 0.067);
    EXPECT_EQ(t.compare.size(), 1u);
    // The population drives the participants, not the fixed mix.
    EXPECT_EQ(clicker::simulate::effective_population(t).types.size(), 2u);

    const std::vector<std::pair<std::string, std::string>> bad{
        {R"({"population": {"types": []}})", "population/types: expected a non-empty list"},
        {R"({"population": {"types": [{"name": "a", "reward": {"mean": 0.1, "sd": 0.4}}]}})", "population/types/0/reward: "},
        {R"({"population": {"types": [{"name": "a", "reward": 0.5, "class": "R+"}]}})", "population/types/0/class: "},
        {R"({"population": {"types": [{"name": "a", "reward": 0.5}], "speed": {"fast_factor": 2}}})",
         "population/speed/fast_factor: "},
        {R"({"population": {"types": [{"name": "a", "reward": 0.5}]}, "strategies": []})", "strategies: give either"},
        {R"({"compare": {}})", "compare: expected a list"},
    };
    for (const auto& [text, start] : bad) {
        auto u = default_trainers();
        const std::string e = clicker::simulate::apply_trainer_json(nlohmann::json::parse(text), u);
        EXPECT_EQ(e.rfind(start, 0), 0u) << text << " gave: " << e;
    }
}

// Every shipped study's simulation.json reads, and its comparisons name the paper.
TEST(SimulationConfig, EveryShippedStudysTrainersRead)
{
    int found_files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(CLICKER_SOURCE_DIR) / "studies")) {
        auto t = default_trainers();
        bool found = false;
        EXPECT_EQ(clicker::simulate::apply_study_trainers(entry.path(), t, found), "") << entry.path();
        EXPECT_TRUE(found) << entry.path() << " has no simulation.json";
        if (!found) {
            continue;
        }
        ++found_files;
        EXPECT_TRUE(t.population) << entry.path();
        EXPECT_FALSE(t.compare.empty()) << entry.path();
        for (const auto& c : t.compare) {
            EXPECT_FALSE(c.value("source", "").empty()) << entry.path() << ": " << c.dump();
        }
    }
    EXPECT_EQ(found_files, 7);
}
