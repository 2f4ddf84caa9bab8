#include "learner/planning/value_iteration.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace clicker::learner::planning {

namespace {

// available(s, a): the action has outcomes in s (its row sums to 1, not 0;
// validate() allows nothing else).
Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> availability(const Mdp& m)
{
    const Eigen::Index n = m.rewards.rows();
    Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> out(n, static_cast<Eigen::Index>(m.transitions.size()));
    for (std::size_t a = 0; a < m.transitions.size(); ++a) {
        const Eigen::VectorXd sums = m.transitions[a] * Eigen::VectorXd::Ones(n);
        for (Eigen::Index s = 0; s < n; ++s) {
            out(s, static_cast<Eigen::Index>(a)) = sums(s) > 0.5;
        }
    }
    return out;
}

} // namespace

ValueIterationResult value_iteration(const Mdp& mdp, const ValueIterationOptions& options)
{
    validate(mdp);
    if (!(options.discount >= 0.0 && options.discount <= 1.0)) {
        throw std::invalid_argument("value iteration: discount must lie in [0, 1]");
    }
    if (!(options.tolerance > 0.0) || options.max_sweeps == 0) {
        throw std::invalid_argument("value iteration: tolerance must be > 0 and max_sweeps >= 1");
    }
    const Eigen::Index n = mdp.rewards.rows();
    const auto num_a = static_cast<Eigen::Index>(mdp.transitions.size());
    const auto available = availability(mdp);
    const double minus_inf = -std::numeric_limits<double>::infinity();

    ValueIterationResult r;
    r.values = Eigen::VectorXd::Zero(n);
    r.q = Eigen::MatrixXd::Constant(n, num_a, minus_inf);
    Eigen::VectorXd next(n);
    const auto backup = [&](const Eigen::VectorXd& v) {
        for (Eigen::Index a = 0; a < num_a; ++a) {
            const Eigen::VectorXd expected = mdp.transitions[static_cast<std::size_t>(a)] * v;
            for (Eigen::Index s = 0; s < n; ++s) {
                r.q(s, a) = available(s, a) ? mdp.rewards(s, a) + options.discount * expected(s) : minus_inf;
            }
        }
    };
    while (r.sweeps < options.max_sweeps) {
        backup(r.values);
        for (Eigen::Index s = 0; s < n; ++s) {
            const bool terminal = !mdp.terminal.empty() && mdp.terminal[static_cast<std::size_t>(s)];
            const double best = r.q.row(s).maxCoeff();
            next(s) = (terminal || best == minus_inf) ? 0.0 : best;
        }
        r.residual = (next - r.values).cwiseAbs().maxCoeff();
        r.values.swap(next);
        ++r.sweeps;
        if (r.residual < options.tolerance) {
            r.converged = true;
            break;
        }
    }
    backup(r.values); // Q consistent with the returned V
    return r;
}

} // namespace clicker::learner::planning
