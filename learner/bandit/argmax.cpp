#include "learner/bandit/argmax.hpp"

#include <random>

namespace clicker::learner::bandit {

std::vector<ActionId> argmax_set(const Eigen::Ref<const Eigen::MatrixXd>& table, Eigen::Index row)
{
    const double top = table.row(row).maxCoeff();
    std::vector<ActionId> best;
    for (Eigen::Index a = 0; a < table.cols(); ++a) {
        if (table(row, a) == top) {
            best.push_back(static_cast<ActionId>(a));
        }
    }
    return best;
}

ActionId random_argmax(const Eigen::Ref<const Eigen::MatrixXd>& table, Eigen::Index row, Rng& rng)
{
    const std::vector<ActionId> best = argmax_set(table, row);
    if (best.size() == 1) {
        return best.front();
    }
    std::uniform_int_distribution<std::size_t> pick(0, best.size() - 1);
    return best[pick(rng)];
}

ActionId random_action(std::size_t num_actions, Rng& rng)
{
    std::uniform_int_distribution<ActionId> pick(0, num_actions - 1);
    return pick(rng);
}

bool coin(double p, Rng& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return u(rng) < p;
}

} // namespace clicker::learner::bandit
