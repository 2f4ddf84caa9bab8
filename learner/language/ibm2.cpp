#include "learner/language/ibm2.hpp"

#include <algorithm>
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

// The training data with every word replaced by its number: natural words
// in vocabulary order, machine words in first-seen order (the null word first).
struct InternedSentence {
    std::vector<std::size_t> words; // [0] is the null word, then the sentence
    double weight = 0.0;
};

struct InternedExample {
    std::vector<std::size_t> command;
    std::vector<InternedSentence> sentences;
};

struct Interned {
    explicit Interned(const std::vector<TrainingExample>& data)
    {
        std::unordered_map<std::string, std::size_t> natural_ids;
        std::unordered_map<std::string, std::size_t> machine_ids;
        for (const TrainingExample& ex : data) {
            for (const std::string& w : ex.command) {
                natural_ids.emplace(w, 0);
            }
        }
        // Vocabulary order (sorted, as std::set holds it) fixes the natural ids.
        std::vector<std::string> sorted;
        for (const auto& [w, id] : natural_ids) {
            sorted.push_back(w);
        }
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t i = 0; i < sorted.size(); ++i) {
            natural_ids[sorted[i]] = i;
        }
        natural = std::move(sorted);
        const auto machine_id = [&](const std::string& w) {
            const auto [it, added] = machine_ids.emplace(w, machine.size());
            if (added) {
                machine.push_back(w);
            }
            return it->second;
        };
        const std::size_t null_id = machine_id(null_word);
        for (const TrainingExample& ex : data) {
            InternedExample ie;
            for (const std::string& w : ex.command) {
                ie.command.push_back(natural_ids.at(w));
            }
            for (const WeightedSentence& ws : ex.sentences) {
                InternedSentence is;
                is.weight = ws.weight;
                is.words.push_back(null_id);
                for (const std::string& w : ws.sentence) {
                    is.words.push_back(machine_id(w));
                }
                ie.sentences.push_back(std::move(is));
            }
            examples.push_back(std::move(ie));
        }
    }

    std::vector<std::string> natural;
    std::vector<std::string> machine;
    std::vector<InternedExample> examples;
};

} // namespace

Ibm2Model::WordIndex::WordIndex(const Ibm2Parameters& p)
{
    for (const std::string& w : p.vocabulary) {
        natural.emplace(w, natural.size());
    }
    const auto add_machine = [this](const std::string& w) { machine.emplace(w, machine.size()); };
    for (const auto& [key, c] : p.word_counts) {
        add_machine(key.second);
    }
    for (const auto& [w, c] : p.machine_counts) {
        add_machine(w);
    }
    joint.assign(natural.size() * machine.size(), 0.0);
    single.assign(machine.size(), 0.0);
    for (const auto& [key, c] : p.word_counts) {
        joint[natural.at(key.first) * machine.size() + machine.at(key.second)] = c;
    }
    for (const auto& [w, c] : p.machine_counts) {
        single[machine.at(w)] = c;
    }
}

Ibm2Model::Ibm2Model(double pseudo_count)
{
    p_.pseudo_count = pseudo_count;
    validate(p_);
}

Ibm2Model::Ibm2Model(Ibm2Parameters parameters) : p_(std::move(parameters))
{
    validate(p_);
    index_ = WordIndex(p_);
}

double Ibm2Model::word_probability(const std::string& natural, const std::string& machine) const
{
    const auto e = index_.natural.find(natural);
    if (e == index_.natural.end()) {
        return 0.0;
    }
    const double n = static_cast<double>(p_.vocabulary.size());
    const auto s = index_.machine.find(machine);
    const bool counted = s != index_.machine.end();
    const double joint = counted ? index_.joint[e->second * index_.machine.size() + s->second] : 0.0;
    const double single = counted ? index_.single[s->second] : 0.0;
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

    // EM runs on interned words and dense count tables: the string-keyed maps
    // of Ibm2Parameters cost most of a block's learning time. The additions
    // happen in the same order as over the maps, so the counts are the same
    // doubles, and the maps are filled once at the end.
    Interned words(data);
    const std::size_t n_machine = words.machine.size();
    const double alpha = p_.pseudo_count;
    const double alpha_n = alpha * static_cast<double>(p_.vocabulary.size());
    std::vector<double> joint(words.natural.size() * n_machine, 0.0);
    std::vector<double> single(n_machine, 0.0);
    std::vector<char> touched(joint.size(), 0);
    std::vector<char> machine_touched(n_machine, 0);

    // The first E-step sees a uniform word table (any constant cancels).
    bool uniform_words = true;
    for (int it = 0; it < iterations; ++it) {
        std::vector<double> next_joint(joint.size(), 0.0);
        std::vector<double> next_single(n_machine, 0.0);
        std::map<LengthPair, std::vector<double>> align_counts;
        for (const InternedExample& ex : words.examples) {
            const std::size_t m = ex.command.size();
            for (const InternedSentence& ws : ex.sentences) {
                const std::size_t l = ws.words.size() - 1; // words[0] is the null word
                const std::vector<double>& q = p_.alignment.at({l, m});
                std::vector<double>& qc = align_counts[{l, m}];
                qc.resize(q.size(), 0.0);
                std::vector<double> terms(l + 1);
                for (std::size_t i = 1; i <= m; ++i) {
                    const std::size_t e = ex.command[i - 1];
                    double sum = 0.0;
                    for (std::size_t j = 0; j <= l; ++j) {
                        const std::size_t s = ws.words[j];
                        const double r = uniform_words ? 1.0 : (alpha + joint[e * n_machine + s]) / (alpha_n + single[s]);
                        terms[j] = q[(i - 1) * (l + 1) + j] * r;
                        sum += terms[j];
                    }
                    for (std::size_t j = 0; j <= l; ++j) {
                        const std::size_t s = ws.words[j];
                        const double delta = sum > 0.0 ? ws.weight * terms[j] / sum : 0.0;
                        next_joint[e * n_machine + s] += delta;
                        touched[e * n_machine + s] = 1;
                        next_single[s] += delta;
                        machine_touched[s] = 1;
                        qc[(i - 1) * (l + 1) + j] += delta;
                    }
                }
            }
        }
        // M-step: normalise the expected counts.
        joint = std::move(next_joint);
        single = std::move(next_single);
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
    // The tables hold every pair EM met, zero counts included, as before.
    for (std::size_t e = 0; e < words.natural.size(); ++e) {
        for (std::size_t s = 0; s < n_machine; ++s) {
            if (touched[e * n_machine + s]) {
                p_.word_counts.emplace(std::make_pair(words.natural[e], words.machine[s]), joint[e * n_machine + s]);
            }
        }
    }
    for (std::size_t s = 0; s < n_machine; ++s) {
        if (machine_touched[s]) {
            p_.machine_counts.emplace(words.machine[s], single[s]);
        }
    }
    index_ = WordIndex(p_);
}

} // namespace clicker::learner::language
