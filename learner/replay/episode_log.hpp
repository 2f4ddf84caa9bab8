#pragma once
// The .episode files of the 2015 logs (BURLAP EpisodeAnalysis text): for each
// step a state ("#EL#" then a YAML flow list, one object per line, long lines
// wrapped onto continuation lines that start with two spaces), "#ES#", the
// action name and the reward; the last state is followed by an empty "#ES#".

#include "learner/cleanup/layout.hpp"

#include <istream>
#include <string>
#include <vector>

namespace clicker::learner::replay {

struct EpisodeLog {
    std::vector<cleanup::Layout> states; // n + 1 states for n steps
    std::vector<std::string> actions;    // n action names
    std::vector<double> rewards;         // n rewards (the human feedback)
};

// Throws std::invalid_argument on anything that does not fit the layout above.
[[nodiscard]] EpisodeLog parse_episode_log(const std::string& text);
[[nodiscard]] EpisodeLog read_episode_log(std::istream& in);

// One state's object list (the lines between "#EL#" and "#ES#").
[[nodiscard]] cleanup::Layout parse_logged_state(const std::vector<std::string>& lines);

// The .feedback files: one line per step with every press of that step's
// window (space separated, possibly none).
[[nodiscard]] std::vector<std::vector<double>> read_feedback_log(std::istream& in);

// Everything in the stream (the .commands files have no trailing newline).
[[nodiscard]] std::string read_command(std::istream& in);

} // namespace clicker::learner::replay
