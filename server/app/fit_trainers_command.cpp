// `clicker fit-trainers --out FILE [--holdout K] SESSION_DIR...`: fits a
// simulated-trainer population to 2015-format session logs (the .episode
// rewards, allFeedback presses and .opt labels; learner/replay/
// feedback_counts.hpp) with learner/trainers/population_fit.hpp, prints the
// fit next to the logged statistics and a held-out check, and writes the
// population and the logged per-step rates into FILE (a study's
// simulation.json: an existing file keeps its other settings). The logic is
// in learner/; this file maps arguments, files and the report.
#include "server/app/commands.hpp"
#include "server/app/folder_name.hpp"

#include "learner/replay/feedback_counts.hpp"
#include "learner/trainers/population_fit.hpp"
#include "learner/trainers/trainer_population.hpp"
#include "server/simulate/population_json.hpp"
#include "server/simulate/simulation_config.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace clicker::app {

namespace {

namespace fs = std::filesystem;
namespace lt = learner::trainers;
using nlohmann::json;

int fit_usage_error(const std::string& message)
{
    std::cerr << "clicker fit-trainers: " << message << "\n";
    return 2;
}

std::string fixed(double v, int decimals = 3)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// A 2015 worker's sessions are <worker>_1, <worker>_2 (one dog each): one trainer.
std::string trainer_of(const std::string& session)
{
    const auto at = session.rfind('_');
    return at == std::string::npos ? session : session.substr(0, at);
}

// FNV-1a: the held-out split depends on the trainer's name only.
std::uint64_t name_hash(const std::string& s)
{
    std::uint64_t h = 1469598103934665603ULL;
    for (const unsigned char c : s) {
        h = (h ^ c) * 1099511628211ULL;
    }
    return h;
}

// The mean over trainers of each one's own rates (trainers without such steps left out).
lt::StepRates mean_over_trainers(const std::vector<lt::TrainerCounts>& trainers)
{
    lt::StepRates sum;
    std::size_t n = 0, nr = 0, nw = 0, nf = 0;
    for (const auto& t : trainers) {
        const lt::StepRates r = lt::pooled_rates({t});
        if (t.steps() > 0) {
            sum.feedback += r.feedback;
            sum.right_share += r.right_share;
            ++n;
        }
        if (t.right() > 0) {
            sum.reward_if_right += r.reward_if_right;
            sum.punish_if_right += r.punish_if_right;
            ++nr;
        }
        if (t.wrong() > 0) {
            sum.reward_if_wrong += r.reward_if_wrong;
            sum.punish_if_wrong += r.punish_if_wrong;
            ++nw;
        }
        if (r.feedback > 0) {
            sum.error += r.error;
            ++nf;
        }
    }
    const auto div = [](double x, std::size_t k) { return k ? x / static_cast<double>(k) : 0.0; };
    sum.feedback = div(sum.feedback, n);
    sum.right_share = div(sum.right_share, n);
    sum.reward_if_right = div(sum.reward_if_right, nr);
    sum.punish_if_right = div(sum.punish_if_right, nr);
    sum.reward_if_wrong = div(sum.reward_if_wrong, nw);
    sum.punish_if_wrong = div(sum.punish_if_wrong, nw);
    sum.error = div(sum.error, nf);
    return sum;
}

void print_rates(const std::vector<std::pair<std::string, lt::StepRates>>& columns)
{
    std::cout << "| rate |";
    for (const auto& [name, r] : columns) {
        std::cout << " " << name << " |";
    }
    std::cout << "\n|---|";
    for (std::size_t i = 0; i < columns.size(); ++i) {
        std::cout << "---:|";
    }
    std::cout << "\n";
    const std::vector<std::pair<const char*, double lt::StepRates::*>> rows{
        {"feedback (explicit feedback per step)", &lt::StepRates::feedback},
        {"reward_if_right", &lt::StepRates::reward_if_right},
        {"punish_if_right", &lt::StepRates::punish_if_right},
        {"reward_if_wrong", &lt::StepRates::reward_if_wrong},
        {"punish_if_wrong", &lt::StepRates::punish_if_wrong},
        {"error (wrong among explicit feedback)", &lt::StepRates::error},
        {"right_share (actions labelled right)", &lt::StepRates::right_share},
    };
    for (const auto& [label, field] : rows) {
        std::cout << "| " << label << " |";
        for (const auto& [name, r] : columns) {
            std::cout << " " << fixed(r.*field) << " |";
        }
        std::cout << "\n";
    }
}

std::string describe(const char* what, const lt::RateDistribution& r)
{
    return std::string(what) + " mean " + fixed(r.mean) + ", sd " + fixed(r.sd) + " (Beta " + fixed(r.alpha(), 2) + ", " +
           fixed(r.beta(), 2) + ")";
}

lt::TrainerPopulation population_of(const lt::PopulationFit& fit, lt::TrainerPopulation base)
{
    lt::TrainerType type;
    type.name = "2015 trainers";
    type.reward = fit.reward;
    type.punish = fit.punish;
    base.types = {type};
    base.epsilon = fit.epsilon;
    base.silent = {}; // the Betas carry the nearly silent trainers
    return base;
}

int run_fit_trainers(const cli::ParsedArgs& args)
{
    const auto out = args.get("out");
    if (!out) {
        return fit_usage_error("--out FILE is required (see 'clicker fit-trainers --help')");
    }
    if (args.positionals().empty()) {
        return fit_usage_error("give at least one SESSION_DIR");
    }
    int holdout = 2;
    if (const auto h = args.get("holdout")) {
        const auto [end, ec] = std::from_chars(h->data(), h->data() + h->size(), holdout);
        if (ec != std::errc{} || end != h->data() + h->size() || holdout < 0 || holdout > 100 || holdout == 1) {
            return fit_usage_error("--holdout takes 0 (no check) or a whole number K from 2 to 100 (1 in K trainers held out)");
        }
    }
    // Read every session first, so that a bad folder writes nothing.
    std::map<std::string, lt::TrainerCounts> by_trainer;
    std::size_t sessions = 0;
    for (const std::string& dir : args.positionals()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) {
            return fit_usage_error("'" + dir + "' is not a readable folder");
        }
        try {
            lt::TrainerCounts c = learner::replay::read_feedback_counts(dir);
            const std::string trainer = trainer_of(folder_name(dir));
            c.name = trainer;
            auto [it, fresh] = by_trainer.try_emplace(trainer, c);
            if (!fresh) {
                it->second += c;
            }
            ++sessions;
        } catch (const std::exception& e) {
            return fit_usage_error("'" + dir + "': " + e.what());
        }
    }
    std::vector<lt::TrainerCounts> trainers;
    for (auto& [name, c] : by_trainer) {
        trainers.push_back(c);
    }
    lt::TrainerCounts all;
    for (const auto& t : trainers) {
        all += t;
    }
    std::cout << "read " << sessions << " sessions: " << trainers.size() << " trainers (a worker's _1 and _2 folders are one), "
              << all.episodes << " episodes, " << all.steps() << " labelled steps, " << all.unlabelled << " unlabelled\n";
    lt::PopulationFit fit;
    try {
        fit = lt::fit_population(trainers);
    } catch (const std::exception& e) {
        std::cerr << "clicker fit-trainers: " << e.what() << "\n";
        return 1;
    }
    std::cout << "\nfitted population (" << fit.sweeps << " sweeps, log-likelihood " << fixed(fit.log_likelihood, 2)
              << "):\n  " << describe("P(reward | judged right) = 1 - mu+:", fit.reward) << "\n  "
              << describe("P(punish | judged wrong) = 1 - mu-:", fit.punish) << "\n  "
              << describe("epsilon:", fit.epsilon) << "\n\n";
    const lt::StepRates pooled = lt::pooled_rates(trainers);
    print_rates({{"logged, pooled over steps", pooled},
                 {"logged, mean over trainers", mean_over_trainers(trainers)},
                 {"fitted population (its mean trainer)", lt::expected_rates(fit.reward, fit.punish, fit.epsilon, pooled.right_share)}});
    std::map<std::string, int> logged_classes;
    for (const auto& t : fit.trainers) {
        ++logged_classes[t.strategy_class];
    }
    lt::TrainerPopulation population;
    {
        // Keep the rest of an existing population (delay, speed, switches) in FILE.
        simulate::TrainerConfig existing = simulate::default_trainers();
        if (fs::exists(*out)) {
            if (const std::string e = simulate::apply_trainer_file(*out, existing); !e.empty()) {
                return fit_usage_error(e);
            }
        }
        population = population_of(fit, existing.population.value_or(lt::TrainerPopulation{}));
    }
    std::map<std::string, int> drawn_classes;
    learner::Rng rng(1);
    constexpr int draws = 10000;
    for (int i = 0; i < draws; ++i) {
        ++drawn_classes[population.draw(rng).strategy_class];
    }
    std::cout << "\nstrategy classes (Loftin et al.'s 0.5 rule): logged trainers (posterior means) |";
    for (const auto& [cls, n] : logged_classes) {
        std::cout << " " << cls << " " << n;
    }
    std::cout << "; drawn from the population |";
    for (const auto& [cls, n] : drawn_classes) {
        std::cout << " " << cls << " " << fixed(100.0 * n / draws, 1) << "%";
    }
    std::cout << "\npresses: " << all.presses << " in " << all.pressed_windows << " windows with a press ("
              << fixed(all.pressed_windows ? static_cast<double>(all.presses) / static_cast<double>(all.pressed_windows) : 0.0, 2)
              << " per window; the learner uses the last)\n";

    json held_out = nullptr;
    if (holdout >= 2) {
        std::vector<lt::TrainerCounts> train, test;
        for (const auto& t : trainers) {
            (name_hash(t.name) % static_cast<std::uint64_t>(holdout) == 0 ? test : train).push_back(t);
        }
        if (train.empty() || test.empty()) {
            std::cout << "\nheld-out check: skipped (the split left one side empty)\n";
        } else {
            const lt::PopulationFit part = lt::fit_population(train);
            const lt::StepRates seen = lt::pooled_rates(test);
            const lt::StepRates train_rates = lt::pooled_rates(train);
            std::size_t test_steps = 0;
            for (const auto& t : test) {
                test_steps += t.steps();
            }
            // A single fixed trainer at the training trainers' pooled rates, as a baseline.
            const double pop_ll = lt::population_log_likelihood(test, part.reward, part.punish, part.epsilon);
            const double fixed_ll = lt::population_log_likelihood(
                test, lt::RateDistribution::fixed(std::min(0.999, train_rates.reward_if_right + train_rates.reward_if_wrong)),
                lt::RateDistribution::fixed(std::min(0.999, train_rates.punish_if_wrong + train_rates.punish_if_right)),
                lt::RateDistribution::fixed(train_rates.error));
            std::cout << "\nheld-out check: " << test.size() << " trainers (name hash mod " << holdout
                      << " = 0) never seen by a fit on the other " << train.size() << ":\n\n";
            print_rates({{"held-out, logged, pooled", seen},
                         {"held-out, logged, mean over trainers", mean_over_trainers(test)},
                         {"fit on the others (its mean trainer)", lt::expected_rates(part.reward, part.punish, part.epsilon, seen.right_share)}});
            std::cout << "\nheld-out log-likelihood per step: fitted population " << fixed(pop_ll / static_cast<double>(test_steps), 4)
                      << ", one fixed trainer at the others' pooled rates " << fixed(fixed_ll / static_cast<double>(test_steps), 4)
                      << " (higher is better)\n";
            held_out = {{"trainers", test.size()},
                        {"fitted_on", train.size()},
                        {"log_likelihood_per_step", fixed(pop_ll / static_cast<double>(test_steps), 4)},
                        {"fixed_trainer_log_likelihood_per_step", fixed(fixed_ll / static_cast<double>(test_steps), 4)}};
        }
    }

    // FILE: the existing settings, with the fitted population and the logged rates to compare with.
    json file = json::object();
    if (fs::exists(*out)) {
        std::ifstream in(*out);
        file = json::parse(in, nullptr, false);
        if (!file.is_object()) {
            return fit_usage_error(*out + " exists but is not a JSON object");
        }
    }
    file.erase("strategies");
    file.erase("delay");
    file["population"] = simulate::population_json(population);
    json compare = file.contains("compare") && file["compare"].is_array() ? file["compare"] : json::array();
    json kept = json::array();
    for (const auto& e : compare) {
        if (!e.is_object() || e.value("kind", "") != "per_step_rates") {
            kept.push_back(e);
        }
    }
    const auto round3 = [](double x) { return std::round(x * 1e4) / 1e4; };
    // Per trainer, averaged: what the population describes (people), whatever
    // the study's stop rule makes each of them train for (pooled over steps,
    // the 2015 sessions that ran longest would decide the rates).
    const lt::StepRates per_trainer = mean_over_trainers(trainers);
    kept.push_back({{"kind", "per_step_rates"},
                    {"average", "trainers"},
                    {"source", "the 2015 logs (" + std::to_string(sessions) + " sessions, " + std::to_string(trainers.size()) +
                                   " trainers, " + std::to_string(all.steps()) +
                                   " labelled steps), each trainer's rates averaged; clicker fit-trainers"},
                    {"tolerance", 0.03},
                    {"rates", {{"feedback", round3(per_trainer.feedback)},
                               {"reward_if_right", round3(per_trainer.reward_if_right)},
                               {"punish_if_right", round3(per_trainer.punish_if_right)},
                               {"reward_if_wrong", round3(per_trainer.reward_if_wrong)},
                               {"punish_if_wrong", round3(per_trainer.punish_if_wrong)}}},
                    {"pooled_over_steps", {{"feedback", round3(pooled.feedback)},
                                           {"reward_if_right", round3(pooled.reward_if_right)},
                                           {"punish_if_right", round3(pooled.punish_if_right)},
                                           {"reward_if_wrong", round3(pooled.reward_if_wrong)},
                                           {"punish_if_wrong", round3(pooled.punish_if_wrong)}}}});
    file["compare"] = kept;
    json source = file.contains("source") && file["source"].is_object() ? file["source"] : json::object();
    source["population"] = "clicker fit-trainers over " + std::to_string(sessions) + " 2015 sessions (" +
                           std::to_string(trainers.size()) + " trainers, " + std::to_string(all.steps()) + " labelled steps)";
    source["fit"] = {{"log_likelihood", round3(fit.log_likelihood)}, {"sweeps", fit.sweeps}, {"held_out", held_out}};
    file["source"] = source;
    {
        std::ofstream o(*out);
        o << file.dump(2) << "\n";
        if (!o) {
            std::cerr << "clicker fit-trainers: cannot write " << *out << "\n";
            return 1;
        }
    }
    std::cout << "\nwrote " << *out << " (population and the logged per-step rates to compare with)\n";
    return 0;
}

} // namespace

Command fit_trainers_command()
{
    Command c;
    c.spec.name = "fit-trainers";
    c.spec.summary = "fit a simulated-trainer population to 2015-format session logs (for clicker simulate)";
    c.spec.options = {
        cli::OptionSpec{"out", "FILE",
                        "required: the simulation.json to write (an existing file keeps its other settings)", false},
        cli::OptionSpec{"holdout", "K",
                        "also fit on all but 1 in K trainers (by a hash of the name) and score the fit on those "
                        "(default 2; 0: no check)",
                        false},
    };
    c.spec.positional_name = "SESSION_DIR...";
    c.spec.positional_help = "session folders of the 2015 logs (episodeNNN.episode, allFeedbackNNN.feedback, "
                             "optimalNNN.opt); a worker's <id>_1 and <id>_2 folders count as one trainer";
    c.run = run_fit_trainers;
    return c;
}

} // namespace clicker::app
