#include "learner/replay/feedback_counts.hpp"

#include "learner/replay/episode_log.hpp"
#include "learner/replay/text_lines.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace clicker::learner::replay {

namespace {

std::string read_file(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    if (!in) {
        throw std::invalid_argument("cannot read " + p.string());
    }
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string stem(std::size_t episode)
{
    std::string n = std::to_string(episode);
    return std::string(3 - std::min<std::size_t>(3, n.size()), '0') + n;
}

std::vector<int> read_labels(const std::filesystem::path& p)
{
    std::vector<int> labels;
    for (const auto& line : split_lines(read_file(p))) {
        if (line.empty()) {
            continue;
        }
        if (line != "0" && line != "1") {
            throw std::invalid_argument(p.string() + ": expected 0 or 1 per line, not '" + line + "'");
        }
        labels.push_back(line == "1" ? 1 : 0);
    }
    return labels;
}

} // namespace

trainers::TrainerCounts read_feedback_counts(const std::filesystem::path& dir)
{
    trainers::TrainerCounts c;
    c.name = dir.filename().string();
    for (std::size_t n = 0;; ++n) {
        const auto episode_file = dir / ("episode" + stem(n) + ".episode");
        if (!std::filesystem::exists(episode_file)) {
            break;
        }
        const EpisodeLog episode = parse_episode_log(read_file(episode_file));
        std::vector<std::vector<double>> presses;
        if (const auto f = dir / ("allFeedback" + stem(n) + ".feedback"); std::filesystem::exists(f)) {
            std::istringstream in(read_file(f));
            presses = read_feedback_log(in);
        }
        std::vector<int> labels;
        if (const auto f = dir / ("optimal" + stem(n) + ".opt"); std::filesystem::exists(f)) {
            labels = read_labels(f);
        }
        ++c.episodes;
        for (std::size_t i = 0; i < episode.rewards.size(); ++i) {
            const double r = episode.rewards[i];
            if (r != 1.0 && r != -1.0 && r != 0.0) {
                throw std::invalid_argument(episode_file.string() + ": a reward other than -1, 0 or 1");
            }
            if (i < presses.size() && !presses[i].empty()) {
                c.presses += presses[i].size();
                ++c.pressed_windows;
            }
            if (i >= labels.size()) {
                ++c.unlabelled;
                continue;
            }
            const bool right = labels[i] == 1;
            auto& slot = r > 0 ? (right ? c.right_reward : c.wrong_reward)
                         : r < 0 ? (right ? c.right_punish : c.wrong_punish)
                                 : (right ? c.right_silent : c.wrong_silent);
            ++slot;
        }
    }
    if (c.episodes == 0) {
        throw std::invalid_argument(dir.string() + " has no episode000.episode");
    }
    return c;
}

} // namespace clicker::learner::replay
