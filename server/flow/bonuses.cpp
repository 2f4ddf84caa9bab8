#include "server/flow/bonuses.hpp"

#include <algorithm>

namespace clicker::flow {

namespace {

double aggregate(const std::string& how, const std::vector<double>& values)
{
    if (how == "mean") {
        double sum = 0;
        for (const double x : values) {
            sum += x;
        }
        return sum / static_cast<double>(values.size());
    }
    if (how == "last") {
        return values.back();
    }
    if (how == "min") {
        return *std::min_element(values.begin(), values.end());
    }
    if (how == "max") {
        return *std::max_element(values.begin(), values.end());
    }
    return values.front(); // the loader accepts only the four above
}

bool meets(const std::string& op, double value, double threshold)
{
    if (op == ">") {
        return value > threshold;
    }
    if (op == ">=") {
        return value >= threshold;
    }
    if (op == "<") {
        return value < threshold;
    }
    return value <= threshold;
}

} // namespace

std::vector<rows::Bonus> evaluate_bonuses(const std::vector<study::BonusRule>& rules, const Participant::Phases& phases,
                                          const std::map<int, SummaryNumbers>& summaries)
{
    std::vector<rows::Bonus> out;
    for (const auto& rule : rules) {
        std::vector<double> values;
        for (const auto& phase : phases) {
            const auto r = summaries.find(phase.index);
            if (phase.type != rule.phase_type || r == summaries.end()) {
                continue;
            }
            if (const auto v = r->second.find(rule.metric); v != r->second.end()) {
                values.push_back(v->second);
            }
        }
        rows::Bonus b;
        b.rule_id = rule.id;
        b.metric = rule.metric;
        b.threshold = rule.threshold;
        b.currency = rule.currency;
        b.reason = rule.reason;
        if (!values.empty()) {
            b.value = aggregate(rule.aggregate, values);
            b.eligible = meets(rule.op, *b.value, rule.threshold);
        }
        b.amount = b.eligible ? rule.amount : "0";
        out.push_back(std::move(b));
    }
    return out;
}

} // namespace clicker::flow
