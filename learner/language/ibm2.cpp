#include "learner/language/ibm2.hpp"

#include <cmath>
#include <stdexcept>

namespace clicker::learner::language {

namespace {

using LengthPair = std::pair<std::size_t, std::size_t>;

const std::string& machine_word(const Tokens& machine, std::size_t j)
{
    static const std::string null_token(null_word);
    return j == 0 ? null_token : machine[j - 1];
}

void validate(const Ibm2Parameters& p)
{
    if (!(p.pseudo_count > 0.0) || !std::isfinite(p.pseudo_count)) {
        throw std::invalid_argument("Ibm2Model: pseudo-count must be positive and finite");
    }
    for (const auto& [key, v] : p.length) {
        if (key.first == 0 || key.second == 0 || !(v >= 0.0 && v <= 1.0)) {
            throw std::invalid_argument("Ibm2Model: bad length parameter");
        }
    }
    for (const auto& [key, q] : p.alignment) {
        if (key.first == 0 || key.second == 0 || q.size() != key.second * (key.first + 1)) {
            throw std::invalid_argument("Ibm2Model: alignment table of the wrong size");
        }
        for (const double v : q) {
            if (!(v >= 0.0 && v <= 1.0)) {
                throw std::invalid_argument("Ibm2Model: bad alignment probability");
            }
        }
    }
    for (const auto& [key, v] : p.word_counts) {
        if (!(v >= 0.0) || !std::isfinite(v) || p.vocabulary.count(key.first) == 0) {
            throw std::invalid_argument("Ibm2Model: bad word count");
        }
    }
    for (const auto& [key, v] : p.machine_counts) {
        if (!(v >= 0.0) || !std::isfinite(v)) {
            throw std::invalid_argument("Ibm2Model: bad machine-word count");
        }
    }
}

} // namespace

Ibm2Model::Ibm2Model(double pseudo_count)
{
    p_.pseudo_count = pseudo_count;
    validate(p_);
}

Ibm2Model::Ibm2Model(Ibm2Parameters parameters) : p_(std::move(parameters))
{
    validate(p_);
}

double Ibm2Model::word_probability(const std::string& natural, const std::string& machine) const
{
    if (p_.vocabulary.count(natural) == 0) {
        return 0.0;
    }
    const double n = static_cast<double>(p_.vocabulary.size());
    const auto jc = p_.word_counts.find({natural, machine});
    const auto sc = p_.machine_counts.find(machine);
    const double joint = jc == p_.word_counts.end() ? 0.0 : jc->second;
    const double single = sc == p_.machine_counts.end() ? 0.0 : sc->second;
    return (p_.pseudo_count + joint) / (p_.pseudo_count * n + single);
}

double Ibm2Model::alignment_probability(std::size_t j, std::size_t i, std::size_t n_m, std::size_t n_e) const
{
    const auto it = p_.alignment.find({n_m, n_e});
    if (it == p_.alignment.end() || i == 0 || i > n_e || j > n_m) {
        return 0.0;
    }
    return it->second[(i - 1) * (n_m + 1) + j];
}

double Ibm2Model::length_probability(std::size_t n_e, std::size_t n_m) const
{
    const auto it = p_.length.find({n_m, n_e});
    return it == p_.length.end() ? 0.0 : it->second;
}

double Ibm2Model::probability(const Tokens& machine, const Tokens& command) const
{
    const std::size_t l = machine.size();
    const std::size_t m = command.size();
    bool length_known = false;
    for (const auto& [key, v] : p_.length) {
        if (key.second == m && v > 0.0) {
            length_known = true;
            break;
        }
    }
    if (!length_known) {
        return 1.0;
    }
    const double eta = length_probability(m, l);
    if (eta == 0.0) {
        return 0.0;
    }
    double p = eta;
    for (std::size_t i = 1; i <= m; ++i) {
        const std::string& e = command[i - 1];
        if (p_.vocabulary.count(e) == 0) {
            continue; // an unknown word says nothing about the sentence
        }
        double sum = 0.0;
        for (std::size_t j = 0; j <= l; ++j) {
            sum += alignment_probability(j, i, l, m) * word_probability(e, machine_word(machine, j));
        }
        p *= sum;
    }
    return p;
}

void Ibm2Model::train(const std::vector<TrainingExample>& data, int iterations)
{
    if (iterations < 0) {
        throw std::invalid_argument("Ibm2Model::train: negative iteration count");
    }
    Ibm2Parameters next;
    next.pseudo_count = p_.pseudo_count;
    std::map<LengthPair, double> pair_weight;
    std::map<std::size_t, double> sentence_weight;
    for (const TrainingExample& ex : data) {
        if (ex.command.empty()) {
            throw std::invalid_argument("Ibm2Model::train: empty command");
        }
        next.vocabulary.insert(ex.command.begin(), ex.command.end());
        for (const WeightedSentence& ws : ex.sentences) {
            if (ws.sentence.empty() || !(ws.weight > 0.0) || !std::isfinite(ws.weight)) {
                throw std::invalid_argument("Ibm2Model::train: empty sentence or weight not positive");
            }
            pair_weight[{ws.sentence.size(), ex.command.size()}] += ws.weight;
            sentence_weight[ws.sentence.size()] += ws.weight;
        }
    }
    for (const auto& [key, w] : pair_weight) {
        next.length[key] = w / sentence_weight[key.first];
        next.alignment[key] = std::vector<double>(key.second * (key.first + 1), 1.0 / static_cast<double>(key.first + 1));
    }
    p_ = std::move(next);

    // The first E-step sees a uniform word table (any constant cancels).
    bool uniform_words = true;
    for (int it = 0; it < iterations; ++it) {
        std::map<std::pair<std::string, std::string>, double> joint;
        std::map<std::string, double> single;
        std::map<LengthPair, std::vector<double>> align_counts;
        for (const TrainingExample& ex : data) {
            const std::size_t m = ex.command.size();
            for (const WeightedSentence& ws : ex.sentences) {
                const std::size_t l = ws.sentence.size();
                const std::vector<double>& q = p_.alignment.at({l, m});
                std::vector<double>& qc = align_counts[{l, m}];
                qc.resize(q.size(), 0.0);
                std::vector<double> terms(l + 1);
                for (std::size_t i = 1; i <= m; ++i) {
                    const std::string& e = ex.command[i - 1];
                    double sum = 0.0;
                    for (std::size_t j = 0; j <= l; ++j) {
                        const double r = uniform_words ? 1.0 : word_probability(e, machine_word(ws.sentence, j));
                        terms[j] = q[(i - 1) * (l + 1) + j] * r;
                        sum += terms[j];
                    }
                    for (std::size_t j = 0; j <= l; ++j) {
                        const double delta = sum > 0.0 ? ws.weight * terms[j] / sum : 0.0;
                        joint[{e, machine_word(ws.sentence, j)}] += delta;
                        single[machine_word(ws.sentence, j)] += delta;
                        qc[(i - 1) * (l + 1) + j] += delta;
                    }
                }
            }
        }
        // M-step: normalise the expected counts.
        p_.word_counts = std::move(joint);
        p_.machine_counts = std::move(single);
        for (auto& [key, qc] : align_counts) {
            const std::size_t l = key.first;
            const std::size_t m = key.second;
            std::vector<double>& q = p_.alignment.at(key);
            for (std::size_t i = 1; i <= m; ++i) {
                double row = 0.0;
                for (std::size_t j = 0; j <= l; ++j) {
                    row += qc[(i - 1) * (l + 1) + j];
                }
                for (std::size_t j = 0; j <= l; ++j) {
                    const double c = qc[(i - 1) * (l + 1) + j];
                    q[(i - 1) * (l + 1) + j] = c > 0.0 ? c / row : 0.0;
                }
            }
        }
        uniform_words = false;
    }
}

} // namespace clicker::learner::language
