#pragma once
// One 2015 session folder's feedback, counted for fitting simulated trainers
// (learner/trainers/population_fit.hpp): for every step of every episode,
// the credited feedback (the .episode reward, the last press of the step's
// window) against the step's .opt label (1: the action was the planner's
// action for the true task, or noop at its goal); allFeedback's presses
// counted too. Steps without a label (a folder without .opt files, as
// `null_*` ones) count as unlabelled.

#include "learner/trainers/population_fit.hpp"

#include <filesystem>

namespace clicker::learner::replay {

// Reads episodeNNN.episode, allFeedbackNNN.feedback and optimalNNN.opt for
// NNN = 000, 001, ... up to the first missing episode file. Throws
// std::invalid_argument for a folder without episodes or a file that does
// not parse (a reward other than -1, 0, 1; a label other than 0, 1).
[[nodiscard]] trainers::TrainerCounts read_feedback_counts(const std::filesystem::path& dir);

} // namespace clicker::learner::replay
