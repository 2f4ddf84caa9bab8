#include "learner/replay/belief_log.hpp"

#include "learner/replay/text_lines.hpp"
#include "learner/replay/java_double.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace clicker::learner::replay {

BeliefLog parse_belief_log(const std::string& text)
{
    BeliefLog log;
    std::vector<std::string> block_names;
    std::vector<double> block_values;
    bool first_block = true;

    const auto close_block = [&]() {
        if (block_names.empty()) {
            throw std::invalid_argument("belief log: empty block");
        }
        if (first_block) {
            log.names = block_names;
            first_block = false;
        } else if (block_names != log.names) {
            throw std::invalid_argument("belief log: block names differ from block 0");
        }
        log.blocks.push_back(block_values);
        block_names.clear();
        block_values.clear();
    };

    for (const std::string& line : split_lines(text)) {
        if (line == "##") {
            close_block();
            continue;
        }
        const std::size_t space = line.find(' ');
        if (space == std::string::npos || space == 0 || space + 1 == line.size()) {
            throw std::invalid_argument("belief log: malformed line '" + line + "'");
        }
        block_values.push_back(parse_java_double(std::string_view(line).substr(0, space)));
        block_names.push_back(line.substr(space + 1));
    }
    close_block();
    return log;
}

BeliefLog read_belief_log(std::istream& in)
{
    std::string text;
    char buf[4096];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
    }
    return parse_belief_log(text);
}

std::string format_belief_log(const BeliefLog& log)
{
    std::string out;
    for (std::size_t b = 0; b < log.blocks.size(); ++b) {
        if (b > 0) {
            out += "\n##\n";
        }
        const std::vector<double>& block = log.blocks[b];
        if (block.size() != log.names.size()) {
            throw std::invalid_argument("belief log: block size differs from the names");
        }
        for (std::size_t j = 0; j < block.size(); ++j) {
            if (j > 0) {
                out.push_back('\n');
            }
            out += java_double_to_string(block[j]);
            out.push_back(' ');
            out += log.names[j];
        }
    }
    return out;
}

double max_abs_difference(const BeliefLog& a, const BeliefLog& b)
{
    if (a.names != b.names || a.blocks.size() != b.blocks.size()) {
        throw std::invalid_argument("belief logs differ in names or number of blocks");
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < a.blocks.size(); ++i) {
        if (a.blocks[i].size() != b.blocks[i].size()) {
            throw std::invalid_argument("belief logs differ in block size");
        }
        for (std::size_t j = 0; j < a.blocks[i].size(); ++j) {
            const double d = std::fabs(a.blocks[i][j] - b.blocks[i][j]);
            if (!(d <= worst)) { // a NaN counts as the worst possible difference
                worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : d;
            }
        }
    }
    return worst;
}

} // namespace clicker::learner::replay
