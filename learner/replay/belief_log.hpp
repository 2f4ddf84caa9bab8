#pragma once
// The .tbeliefs / .sbeliefs files of the 2015 logs: one block per belief
// snapshot (block 0 = the prior, block i+1 = after step i), blocks separated
// by a line "##", each line "<p> <name>", numbers in Java Double.toString
// spelling, no newline after the last line.

#include <istream>
#include <string>
#include <vector>

namespace clicker::learner::replay {

struct BeliefLog {
    std::vector<std::string> names;          // hypothesis names, in log order
    std::vector<std::vector<double>> blocks; // blocks[i][j] = p of names[j] in block i
};

// Throws std::invalid_argument on a malformed line, an empty file, or a block
// whose names differ from block 0's (in content or order).
[[nodiscard]] BeliefLog parse_belief_log(const std::string& text);
[[nodiscard]] BeliefLog read_belief_log(std::istream& in);

// The exact text layout the Java code wrote.
[[nodiscard]] std::string format_belief_log(const BeliefLog& log);

// max over blocks and entries of |a - b|; throws std::invalid_argument if the
// names or the number of blocks differ.
[[nodiscard]] double max_abs_difference(const BeliefLog& a, const BeliefLog& b);

} // namespace clicker::learner::replay
