#include "learner/trainers/population_fit.hpp"

#include "learner/trainers/trainer_population.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace clicker::learner::trainers {

namespace {

double ratio(std::size_t a, std::size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }
double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }
double logit(double p) { return std::log(p / (1.0 - p)); }
double midpoint(std::size_t j, std::size_t cells) { return (static_cast<double>(j) + 0.5) / static_cast<double>(cells); }

// The population's probability of each grid cell: exact Beta masses, or the
// whole mass on the cell holding a fixed value.
std::vector<double> cell_masses(const RateDistribution& d, std::size_t cells)
{
    std::vector<double> w(cells, 0.0);
    if (d.sd == 0.0) {
        w[std::min(cells - 1, static_cast<std::size_t>(d.mean * static_cast<double>(cells)))] = 1.0;
        return w;
    }
    const double a = d.alpha();
    const double b = d.beta();
    double below = 0.0;
    for (std::size_t j = 0; j < cells; ++j) {
        const double upper = j + 1 == cells ? 1.0 : boost::math::ibeta(a, b, static_cast<double>(j + 1) / static_cast<double>(cells));
        w[j] = std::max(0.0, upper - below);
        below = upper;
    }
    return w;
}

// Every trainer's likelihood on the (reward, punish, epsilon) grid, scaled by its maximum.
struct Grid {
    std::size_t g = 0; // reward and punish cells
    std::size_t e = 0; // epsilon cells
    std::vector<std::vector<double>> like; // [trainer][(j g + k) e + l]
    std::vector<double> log_scale;         // [trainer]

    Grid(const std::vector<TrainerCounts>& trainers, const FitOptions& o) : g(o.grid), e(o.epsilon_grid)
    {
        if (g < 2 || e < 2) {
            throw std::invalid_argument("the fit needs at least 2 grid cells per parameter");
        }
        for (const auto& t : trainers) {
            if (t.steps() == 0) {
                continue;
            }
            std::vector<double> ll(g * g * e);
            double best = -INFINITY;
            for (std::size_t j = 0; j < g; ++j) {
                const double r = midpoint(j, g);
                for (std::size_t k = 0; k < g; ++k) {
                    const double p = midpoint(k, g);
                    for (std::size_t l = 0; l < e; ++l) {
                        const double eps = midpoint(l, e);
                        const double rr = (1 - eps) * r, rp = eps * p, wr = eps * r, wp = (1 - eps) * p;
                        const double v = static_cast<double>(t.right_reward) * std::log(rr) +
                                         static_cast<double>(t.right_punish) * std::log(rp) +
                                         static_cast<double>(t.right_silent) * std::log1p(-rr - rp) +
                                         static_cast<double>(t.wrong_reward) * std::log(wr) +
                                         static_cast<double>(t.wrong_punish) * std::log(wp) +
                                         static_cast<double>(t.wrong_silent) * std::log1p(-wr - wp);
                        ll[(j * g + k) * e + l] = v;
                        best = std::max(best, v);
                    }
                }
            }
            for (double& v : ll) {
                v = std::exp(v - best);
            }
            like.push_back(std::move(ll));
            log_scale.push_back(best);
        }
        if (like.empty()) {
            throw std::invalid_argument("no trainer has a labelled step to fit");
        }
    }

    [[nodiscard]] double log_likelihood(const std::vector<double>& wr, const std::vector<double>& wp,
                                        const std::vector<double>& we) const
    {
        double total = 0.0;
        for (std::size_t i = 0; i < like.size(); ++i) {
            double s = 0.0;
            for (std::size_t j = 0; j < g; ++j) {
                for (std::size_t k = 0; k < g; ++k) {
                    const double wjk = wr[j] * wp[k];
                    if (wjk == 0.0) {
                        continue;
                    }
                    const double* row = &like[i][(j * g + k) * e];
                    for (std::size_t l = 0; l < e; ++l) {
                        s += row[l] * wjk * we[l];
                    }
                }
            }
            total += std::log(std::max(s, 1e-300)) + log_scale[i];
        }
        return total;
    }

    // Each trainer's likelihood as a function of one parameter's cell, the
    // other two summed out under their masses (axis 0 reward, 1 punish, 2 epsilon).
    [[nodiscard]] std::vector<std::vector<double>> profile(int axis, const std::vector<double>& wr,
                                                           const std::vector<double>& wp,
                                                           const std::vector<double>& we) const
    {
        const std::size_t n = axis == 2 ? e : g;
        std::vector<std::vector<double>> out(like.size(), std::vector<double>(n, 0.0));
        for (std::size_t i = 0; i < like.size(); ++i) {
            for (std::size_t j = 0; j < g; ++j) {
                for (std::size_t k = 0; k < g; ++k) {
                    const double* row = &like[i][(j * g + k) * e];
                    for (std::size_t l = 0; l < e; ++l) {
                        const double w = (axis == 0 ? 1.0 : wr[j]) * (axis == 1 ? 1.0 : wp[k]) * (axis == 2 ? 1.0 : we[l]);
                        out[i][axis == 0 ? j : axis == 1 ? k : l] += row[l] * w;
                    }
                }
            }
        }
        return out;
    }
};

struct BetaParams {
    double logit_mean = 0.0;
    double log_concentration = std::log(2.0);
    [[nodiscard]] RateDistribution distribution() const
    {
        const double m = logistic(logit_mean);
        const double k = std::exp(log_concentration);
        return RateDistribution::from_beta(m * k, (1.0 - m) * k);
    }
};

BetaParams start_at(double mean, double concentration)
{
    const double m = std::clamp(mean, 0.02, 0.98);
    return BetaParams{logit(m), std::log(concentration)};
}

} // namespace

TrainerCounts& TrainerCounts::operator+=(const TrainerCounts& o)
{
    right_reward += o.right_reward;
    right_punish += o.right_punish;
    right_silent += o.right_silent;
    wrong_reward += o.wrong_reward;
    wrong_punish += o.wrong_punish;
    wrong_silent += o.wrong_silent;
    unlabelled += o.unlabelled;
    presses += o.presses;
    pressed_windows += o.pressed_windows;
    episodes += o.episodes;
    return *this;
}

StepRates pooled_rates(const std::vector<TrainerCounts>& trainers)
{
    TrainerCounts all;
    for (const auto& t : trainers) {
        all += t;
    }
    StepRates r;
    r.steps = all.steps();
    const std::size_t explicit_feedback = all.right_reward + all.right_punish + all.wrong_reward + all.wrong_punish;
    r.right_share = ratio(all.right(), r.steps);
    r.feedback = ratio(explicit_feedback, r.steps);
    r.reward_if_right = ratio(all.right_reward, all.right());
    r.punish_if_right = ratio(all.right_punish, all.right());
    r.reward_if_wrong = ratio(all.wrong_reward, all.wrong());
    r.punish_if_wrong = ratio(all.wrong_punish, all.wrong());
    r.error = ratio(all.right_punish + all.wrong_reward, explicit_feedback);
    return r;
}

StepRates expected_rates(const RateDistribution& reward, const RateDistribution& punish, const RateDistribution& epsilon,
                         double right_share)
{
    const double e = epsilon.mean;
    StepRates r;
    r.right_share = right_share;
    r.reward_if_right = (1 - e) * reward.mean;
    r.punish_if_right = e * punish.mean;
    r.reward_if_wrong = e * reward.mean;
    r.punish_if_wrong = (1 - e) * punish.mean;
    const double wrong_feedback = right_share * r.punish_if_right + (1 - right_share) * r.reward_if_wrong;
    r.feedback = right_share * (r.reward_if_right + r.punish_if_right) +
                 (1 - right_share) * (r.reward_if_wrong + r.punish_if_wrong);
    r.error = r.feedback > 0 ? wrong_feedback / r.feedback : 0.0;
    return r;
}

double population_log_likelihood(const std::vector<TrainerCounts>& trainers, const RateDistribution& reward,
                                 const RateDistribution& punish, const RateDistribution& epsilon, const FitOptions& options)
{
    const Grid grid(trainers, options);
    return grid.log_likelihood(cell_masses(reward, grid.g), cell_masses(punish, grid.g), cell_masses(epsilon, grid.e));
}

PopulationFit fit_population(const std::vector<TrainerCounts>& trainers, const FitOptions& options)
{
    const Grid grid(trainers, options);
    const StepRates pooled = pooled_rates(trainers);
    // Start broad, at the pooled chances of pressing when judged right or wrong.
    std::array<BetaParams, 3> params{start_at(pooled.reward_if_right + pooled.reward_if_wrong, 2.0),
                                     start_at(pooled.punish_if_wrong + pooled.punish_if_right, 2.0),
                                     start_at(std::max(pooled.error, 0.05), 4.0)};
    std::array<std::vector<double>, 3> masses;
    for (int a = 0; a < 3; ++a) {
        masses[a] = cell_masses(params[a].distribution(), a == 2 ? grid.e : grid.g);
    }
    double current = grid.log_likelihood(masses[0], masses[1], masses[2]);
    PopulationFit fit;
    for (fit.sweeps = 1; fit.sweeps <= options.max_sweeps; ++fit.sweeps) {
        const double before = current;
        for (int axis = 0; axis < 3; ++axis) {
            const auto prof = grid.profile(axis, masses[0], masses[1], masses[2]);
            const std::size_t cells = axis == 2 ? grid.e : grid.g;
            const auto objective = [&](const BetaParams& p) {
                const auto w = cell_masses(p.distribution(), cells);
                double total = 0.0;
                for (std::size_t i = 0; i < prof.size(); ++i) {
                    double s = 0.0;
                    for (std::size_t j = 0; j < cells; ++j) {
                        s += prof[i][j] * w[j];
                    }
                    total += std::log(std::max(s, 1e-300)) + grid.log_scale[i];
                }
                return -total;
            };
            BetaParams p = params[axis];
            const auto mean_step = boost::math::tools::brent_find_minima(
                [&](double x) { return objective(BetaParams{x, p.log_concentration}); }, -7.0, 7.0, 30);
            p.logit_mean = mean_step.first;
            const auto k_step = boost::math::tools::brent_find_minima(
                [&](double x) { return objective(BetaParams{p.logit_mean, x}); }, std::log(0.2), std::log(2000.0), 30);
            p.log_concentration = k_step.first;
            if (-k_step.second >= current - 1e-12) {
                params[axis] = p;
                masses[axis] = cell_masses(p.distribution(), cells);
                current = -k_step.second;
            }
        }
        if (current - before < options.tolerance) {
            break;
        }
    }
    fit.sweeps = std::min(fit.sweeps, options.max_sweeps);
    fit.reward = params[0].distribution();
    fit.punish = params[1].distribution();
    fit.epsilon = params[2].distribution();
    fit.log_likelihood = current;
    // Each trainer's posterior means under the fitted population.
    std::size_t i = 0;
    for (const auto& t : trainers) {
        if (t.steps() == 0) {
            continue;
        }
        double total = 0, r = 0, q = 0, e = 0;
        for (std::size_t j = 0; j < grid.g; ++j) {
            for (std::size_t k = 0; k < grid.g; ++k) {
                for (std::size_t l = 0; l < grid.e; ++l) {
                    const double w = grid.like[i][(j * grid.g + k) * grid.e + l] * masses[0][j] * masses[1][k] * masses[2][l];
                    total += w;
                    r += w * midpoint(j, grid.g);
                    q += w * midpoint(k, grid.g);
                    e += w * midpoint(l, grid.e);
                }
            }
        }
        TrainerEstimate est{t.name, t.steps(), r / total, q / total, e / total, {}};
        est.strategy_class = strategy_class(1.0 - est.reward, 1.0 - est.punish);
        fit.trainers.push_back(est);
        ++i;
    }
    return fit;
}

} // namespace clicker::learner::trainers
