#pragma once
// A trainer population (learner/trainers/trainer_population.hpp) as the
// "population" object of a study's simulation.json or a --trainers file
// (docs/SIMULATE.md, "Trainer populations"), read without exceptions
// escaping and written back (clicker fit-trainers).

#include "learner/trainers/trainer_population.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace clicker::simulate {

// Returns an error sentence with the field's path ("population/types/0/reward: ..."), or empty.
[[nodiscard]] std::string read_population(const nlohmann::json& j, learner::trainers::TrainerPopulation& out);

[[nodiscard]] nlohmann::json population_json(const learner::trainers::TrainerPopulation& p);
[[nodiscard]] nlohmann::json rate_json(const learner::trainers::RateDistribution& r);

} // namespace clicker::simulate
