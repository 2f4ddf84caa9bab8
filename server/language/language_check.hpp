#pragma once
// What `clicker check` (and `clicker serve` at start-up) verifies of a block
// whose task prior comes from a dog's language model: the pre-trained model
// it names loads, and the model's prior for the block's command covers the
// learner's tasks. Running the prior here means a live session never meets
// a language block it cannot resolve.

#include "learner/cleanup/layout_json.hpp"
#include "server/study/study_error.hpp"
#include "server/study/study_resources.hpp"
#include "server/training/block_spec.hpp"

#include <string>
#include <vector>

namespace clicker::language {

[[nodiscard]] std::vector<study::StudyError> check_language_prior(const training::BlockSpec& spec,
                                                                  const learner::cleanup::Environment& environment,
                                                                  const study::StudyResources& resources,
                                                                  const std::string& json_path);

} // namespace clicker::language
