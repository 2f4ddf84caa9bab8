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
        "verification_pass": 1, "patience_steps": 40, "page_seconds": [1, 2]})"),
                                          t);
    ASSERT_EQ(error, "");
    ASSERT_EQ(t.strategies.size(), 1u);
    EXPECT_DOUBLE_EQ(t.strategies[0].strategy.mu_plus, 0.1);
    EXPECT_DOUBLE_EQ(t.strategies[0].weight, 2.0);
    EXPECT_EQ(t.delay.distribution, "uniform");
    EXPECT_DOUBLE_EQ(t.delay.high, 0.9);
    EXPECT_DOUBLE_EQ(t.verification_pass, 1.0);
    EXPECT_EQ(t.patience_steps, 40);
    EXPECT_DOUBLE_EQ(t.page_seconds_max, 2.0);
    EXPECT_DOUBLE_EQ(t.screening_pass, 0.97); // untouched
}

TEST(SimulationConfig, EachBadFieldIsNamed)
{
    auto t = default_trainers();
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"screening_pass": 1.5})"), t),
              "screening_pass: expected a probability from 0 to 1");
    EXPECT_EQ(apply_trainer_json(json::parse(R"({"patience": 3})"), t), "patience: unknown field");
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
