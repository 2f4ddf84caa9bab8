#include "learner/planning/mdp.hpp"

#include "learner/cleanup/cleanup_world.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace clicker::learner::planning {

void validate(const Mdp& m)
{
    const Eigen::Index s = m.rewards.rows();
    if (m.transitions.empty() || m.rewards.cols() != static_cast<Eigen::Index>(m.transitions.size())) {
        throw std::invalid_argument("mdp: rewards must have one column per action (" +
                                    std::to_string(m.transitions.size()) + ")");
    }
    if (!m.terminal.empty() && m.terminal.size() != static_cast<std::size_t>(s)) {
        throw std::invalid_argument("mdp: terminal must be empty or have one flag per state");
    }
    for (std::size_t a = 0; a < m.transitions.size(); ++a) {
        const auto& t = m.transitions[a];
        if (t.rows() != s || t.cols() != s) {
            throw std::invalid_argument("mdp: transition matrix " + std::to_string(a) + " is not S x S");
        }
        for (Eigen::Index row = 0; row < s; ++row) {
            double sum = 0.0;
            for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(t, row); it; ++it) {
                if (it.value() < 0.0) {
                    throw std::invalid_argument("mdp: negative transition probability");
                }
                sum += it.value();
            }
            if (std::abs(sum) > 1e-9 && std::abs(sum - 1.0) > 1e-9) {
                throw std::invalid_argument("mdp: row " + std::to_string(row) + " of action " + std::to_string(a) +
                                            " sums to " + std::to_string(sum));
            }
        }
    }
}

Mdp cleanup_mdp(const cleanup::StateSpace& space, const std::function<double(StateId, ActionId, StateId)>& reward,
                const std::function<bool(StateId)>& terminal, bool include_noop)
{
    const auto n = static_cast<Eigen::Index>(space.size());
    Mdp m;
    m.rewards = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(cleanup::num_actions));
    m.terminal.resize(space.size());
    for (StateId s = 0; s < space.size(); ++s) {
        m.terminal[s] = terminal(s);
    }
    for (ActionId a = 0; a < cleanup::num_actions; ++a) {
        std::vector<Eigen::Triplet<double>> entries;
        if (a != cleanup::id(cleanup::Action::noop) || include_noop) {
            entries.reserve(space.size());
            for (StateId s = 0; s < space.size(); ++s) {
                const StateId t = space.next(s, a);
                if (t != cleanup::StateSpace::none) {
                    entries.emplace_back(static_cast<int>(s), static_cast<int>(t), 1.0);
                    m.rewards(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(a)) = reward(s, a, t);
                }
            }
        }
        Eigen::SparseMatrix<double, Eigen::RowMajor> matrix(n, n);
        matrix.setFromTriplets(entries.begin(), entries.end());
        m.transitions.push_back(std::move(matrix));
    }
    return m;
}

} // namespace clicker::learner::planning
