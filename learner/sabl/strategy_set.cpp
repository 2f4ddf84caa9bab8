#include "learner/sabl/strategy_set.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace clicker::learner::sabl {

std::size_t StrategySet::index_of(std::string_view name) const
{
    for (std::size_t k = 0; k < strategies.size(); ++k) {
        if (strategies[k].name == name) {
            return k;
        }
    }
    throw std::invalid_argument("no feedback strategy named '" + std::string(name) + "'");
}

StrategySet default_2015_strategies()
{
    StrategySet set;
    set.strategies = {
        FeedbackStrategy{"balanced", 0.75, 0.75, 0.1},
        FeedbackStrategy{"R+/P-", 0.75, 0.85, 0.1},
        FeedbackStrategy{"R-/P+", 0.85, 0.75, 0.1},
    };
    set.prior = Eigen::VectorXd(3);
    set.prior << 0.32, 0.36, 0.32;
    return set;
}

void validate(const StrategySet& set)
{
    if (set.strategies.empty()) {
        throw std::invalid_argument("a strategy set needs at least one strategy");
    }
    if (static_cast<std::size_t>(set.prior.size()) != set.strategies.size()) {
        throw std::invalid_argument("strategy prior must have one entry per strategy");
    }
    double total = 0.0;
    for (std::size_t k = 0; k < set.strategies.size(); ++k) {
        validate(set.strategies[k]);
        for (std::size_t j = 0; j < k; ++j) {
            if (set.strategies[j].name == set.strategies[k].name) {
                throw std::invalid_argument("duplicate feedback strategy name '" + set.strategies[k].name + "'");
            }
        }
        const double p = set.prior(static_cast<Eigen::Index>(k));
        if (!(p >= 0.0) || !std::isfinite(p)) {
            throw std::invalid_argument("strategy prior entries must be finite and non-negative");
        }
        total += p;
    }
    if (std::abs(total - 1.0) > 1e-6) {
        throw std::invalid_argument("strategy prior must sum to 1");
    }
}

} // namespace clicker::learner::sabl
