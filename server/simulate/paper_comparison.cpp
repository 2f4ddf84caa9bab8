#include "server/simulate/paper_comparison.hpp"

#include "server/export/block_summary.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace clicker::simulate {

using nlohmann::json;

namespace {

std::string text(const json& e, const char* key)
{
    const auto it = e.find(key);
    return it != e.end() && it->is_string() ? it->get<std::string>() : std::string();
}

double number(const json& e, const char* key, const std::string& kind)
{
    const auto it = e.find(key);
    if (it == e.end() || !it->is_number()) {
        throw std::runtime_error("compare: a " + kind + " entry needs a number \"" + key + "\"");
    }
    return it->get<double>();
}

double tolerance_of(const json& e, double fallback)
{
    const auto it = e.find("tolerance");
    return it != e.end() && it->is_number() ? it->get<double>() : fallback;
}

// Per training block of the study: what the comparisons read, from the export's own summaries.
struct Blocks {
    std::vector<exporting::BlockSummary> summaries;
    std::map<std::string, double> accuracy; // session -> the summary's final policy accuracy
};

Blocks load_blocks(SQLite::Database& db, const std::string& study)
{
    Blocks b;
    exporting::ExportOptions options;
    options.study = study;
    for (auto& s : exporting::block_summaries(db, options)) {
        if (s.block.phase_type == "training" && s.block.ended_us) {
            b.summaries.push_back(std::move(s));
        }
    }
    SQLite::Statement q(db, "SELECT session_id, json_extract(summary, '$.accuracy') FROM training_sessions "
                            "WHERE json_extract(summary, '$.accuracy') IS NOT NULL");
    while (q.executeStep()) {
        b.accuracy[q.getColumn(0).getString()] = q.getColumn(1).getDouble();
    }
    return b;
}

struct MethodTotals {
    std::size_t blocks = 0, steps = 0, inputs = 0, correct = 0, wrong = 0;
};

MethodTotals method_totals(const Blocks& b, const std::string& method)
{
    MethodTotals t;
    for (const auto& s : b.summaries) {
        if (s.block.learner.value_or("") != method) {
            continue;
        }
        ++t.blocks;
        t.steps += s.scored_actions;
        t.inputs += s.reward_presses + s.punish_presses + s.suggestions;
        t.correct += s.correct_presses + s.correct_suggestions;
        t.wrong += s.wrong_presses + s.wrong_suggestions;
    }
    return t;
}

std::optional<double> share(std::size_t part, std::size_t whole)
{
    return whole == 0 ? std::nullopt : std::optional<double>(static_cast<double>(part) / static_cast<double>(whole));
}

void strategy_shares(const Blocks& b, const json& e, std::vector<ComparisonRow>& out)
{
    const auto shares = e.find("shares");
    if (shares == e.end() || !shares->is_object()) {
        throw std::runtime_error("compare: a strategy_shares entry needs \"shares\": {class: share}");
    }
    std::optional<double> min_accuracy;
    if (e.contains("min_accuracy")) {
        min_accuracy = number(e, "min_accuracy", "strategy_shares");
    }
    std::map<std::string, std::size_t> counts;
    std::size_t n = 0;
    for (const auto& s : b.summaries) {
        if (s.strategy.strategy.empty()) {
            continue;
        }
        if (min_accuracy) {
            const auto a = b.accuracy.find(s.block.session_id);
            if (a == b.accuracy.end() || a->second < *min_accuracy) {
                continue;
            }
        }
        ++counts[s.strategy.strategy];
        ++n;
    }
    for (const auto& [cls, paper] : shares->items()) {
        ComparisonRow r{"strategy_shares", cls, paper.get<double>(), share(counts[cls], n), tolerance_of(e, 0.10),
                        std::nullopt, n, text(e, "source")};
        out.push_back(r);
    }
}

void trainer_error(const Blocks& b, const json& e, std::vector<ComparisonRow>& out)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto& s : b.summaries) {
        if (s.strategy.error) {
            sum += *s.strategy.error;
            ++n;
        }
    }
    out.push_back({"trainer_error", "mean trainer error per block", number(e, "value", "trainer_error"),
                   n ? std::optional<double>(sum / static_cast<double>(n)) : std::nullopt, tolerance_of(e, 0.03),
                   std::nullopt, n, text(e, "source")});
}

// A participant's scored steps by label and credited feedback: [right][punish, none, reward].
struct LabelCounts {
    std::size_t c[2][3] = {{0, 0, 0}, {0, 0, 0}};
    [[nodiscard]] std::size_t right() const { return c[1][0] + c[1][1] + c[1][2]; }
    [[nodiscard]] std::size_t wrong() const { return c[0][0] + c[0][1] + c[0][2]; }
    // name -> (count, of how many steps)
    [[nodiscard]] std::map<std::string, std::pair<std::size_t, std::size_t>> rates() const
    {
        return {{"feedback", {c[1][0] + c[1][2] + c[0][0] + c[0][2], right() + wrong()}},
                {"reward_if_right", {c[1][2], right()}},
                {"punish_if_right", {c[1][0], right()}},
                {"reward_if_wrong", {c[0][2], wrong()}},
                {"punish_if_wrong", {c[0][0], wrong()}}};
    }
};

void per_step_rates(SQLite::Database& db, const std::string& study, const json& e, std::vector<ComparisonRow>& out)
{
    const auto rates = e.find("rates");
    if (rates == e.end() || !rates->is_object()) {
        throw std::runtime_error("compare: a per_step_rates entry needs \"rates\": {name: rate}");
    }
    // "trainers" (default): each participant's own rates, averaged over the
    // participants, as the population describes people whatever the stop
    // rule makes them train for; "steps": pooled over every step.
    const std::string average = e.value("average", std::string("trainers"));
    if (average != "trainers" && average != "steps") {
        throw std::runtime_error("compare: per_step_rates \"average\" is \"trainers\" or \"steps\"");
    }
    // Scored steps of the study's Cleanup blocks by participant, label and credited feedback.
    SQLite::Statement q(db, "SELECT s.participant_id, t.optimal, t.credited_value, COUNT(*) FROM training_steps t "
                            "JOIN training_sessions s ON s.session_id = t.session_id "
                            "JOIN participants p ON p.participant_id = s.participant_id "
                            "WHERE p.study = ? AND json_extract(s.block, '$.domain') = 'cleanup' "
                            "AND t.optimal IS NOT NULL GROUP BY s.participant_id, t.optimal, t.credited_value");
    q.bind(1, study);
    std::map<std::string, LabelCounts> by_participant;
    LabelCounts all;
    while (q.executeStep()) {
        const int right = q.getColumn(1).getInt() == 1 ? 1 : 0;
        const int f = q.getColumn(2).getInt();
        const auto n = static_cast<std::size_t>(q.getColumn(3).getInt64());
        by_participant[q.getColumn(0).getString()].c[right][f > 0 ? 2 : f < 0 ? 0 : 1] += n;
        all.c[right][f > 0 ? 2 : f < 0 ? 0 : 1] += n;
    }
    const auto pooled = all.rates();
    for (const auto& [name, paper] : rates->items()) {
        const auto m = pooled.find(name);
        if (m == pooled.end()) {
            throw std::runtime_error("compare: per_step_rates has no rate \"" + name + "\"");
        }
        ComparisonRow r{"per_step_rates", name + (average == "trainers" ? " (mean over trainers)" : " (pooled)"),
                        paper.get<double>(), std::nullopt, tolerance_of(e, 0.03), std::nullopt, 0, text(e, "source")};
        if (average == "steps") {
            r.simulated = share(m->second.first, m->second.second);
            r.n = m->second.second;
        } else {
            double sum = 0.0;
            for (const auto& [participant, counts] : by_participant) {
                const auto [k, of] = counts.rates().at(name);
                if (of > 0) {
                    sum += static_cast<double>(k) / static_cast<double>(of);
                    ++r.n;
                }
            }
            if (r.n > 0) {
                r.simulated = sum / static_cast<double>(r.n);
            }
        }
        out.push_back(r);
    }
}

std::string format(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

std::string format(const std::optional<double>& v) { return v ? format(*v) : std::string("-"); }

} // namespace

bool ComparisonRow::within() const
{
    if (!simulated) {
        return false;
    }
    if (minimum) {
        return *simulated >= *minimum;
    }
    return paper && std::abs(*simulated - *paper) <= tolerance + 1e-12;
}

std::vector<ComparisonRow> compare_with_paper(const std::filesystem::path& db_file, const std::string& study_name,
                                              const json& compare)
{
    const auto db = storage::open_database(db_file, storage::Access::read_only);
    const Blocks blocks = load_blocks(*db, study_name);
    std::vector<ComparisonRow> out;
    for (const auto& e : compare) {
        if (!e.is_object()) {
            throw std::runtime_error("compare: every entry must be an object with a \"kind\"");
        }
        const std::string kind = text(e, "kind");
        if (kind == "strategy_shares") {
            strategy_shares(blocks, e, out);
        } else if (kind == "trainer_error") {
            trainer_error(blocks, e, out);
        } else if (kind == "feedback_rate" || kind == "correctness") {
            const std::string method = text(e, "method");
            const MethodTotals t = method_totals(blocks, method);
            const bool rate = kind == "feedback_rate";
            out.push_back({kind, method + (rate ? " feedback rate" : " correctness"), number(e, "value", kind),
                           rate ? share(t.inputs, t.steps) : share(t.correct, t.correct + t.wrong),
                           tolerance_of(e, 0.10), std::nullopt, t.blocks, text(e, "source")});
        } else if (kind == "correctness_gain") {
            const MethodTotals a = method_totals(blocks, text(e, "method"));
            const MethodTotals b = method_totals(blocks, text(e, "minus"));
            const auto ca = share(a.correct, a.correct + a.wrong);
            const auto cb = share(b.correct, b.correct + b.wrong);
            ComparisonRow r{kind, text(e, "method") + " - " + text(e, "minus") + " correctness", number(e, "value", kind),
                            ca && cb ? std::optional<double>(*ca - *cb) : std::nullopt, tolerance_of(e, 0.0),
                            std::nullopt, a.blocks + b.blocks, text(e, "source")};
            if (e.contains("min")) {
                r.minimum = number(e, "min", kind);
            }
            out.push_back(r);
        } else if (kind == "per_step_rates") {
            per_step_rates(*db, study_name, e, out);
        } else {
            throw std::runtime_error("compare: unknown kind \"" + kind + "\"");
        }
    }
    return out;
}

std::string format_comparison(const std::vector<ComparisonRow>& rows)
{
    std::ostringstream o;
    o << "| measure | paper | simulated | difference | allowed | within | n | source |\n"
         "|---|---:|---:|---:|---|---|---:|---|\n";
    for (const auto& r : rows) {
        const std::string diff = r.simulated && r.paper ? format(*r.simulated - *r.paper) : std::string("-");
        const std::string allowed = r.minimum ? ">= " + format(*r.minimum) : "+/- " + format(r.tolerance);
        o << "| " << r.measure << " | " << format(r.paper) << " | " << format(r.simulated) << " | " << diff
          << " | " << allowed << " | " << (r.within() ? "yes" : "**no**") << " | " << r.n << " | " << r.source << " |\n";
    }
    return o.str();
}

} // namespace clicker::simulate
