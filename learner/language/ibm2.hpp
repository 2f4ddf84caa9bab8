#pragma once
// IBM Model 2 for P(natural command e | machine sentence m), trained by
// weakly supervised EM on commands paired with weighted machine sentences
// (RSS 2015; generalResearch MTModule / MTEMModule):
//
//   P(e | m) = eta(n_e | n_m) * prod_i sum_{j=0..n_m} q(j | i, n_m, n_e) r(e_i | m_j)
//
// with m_0 the null word. The alignment sum factorises over natural
// positions, so it is computed exactly (the study code averaged 1000 sampled
// alignments). Conventions of the study code kept here:
//  * a natural word outside the training vocabulary contributes a factor 1;
//  * eta(n_e | n_m) = 0 for a sentence length never seen with this command
//    length gives P = 0; a command length never seen with any sentence
//    length gives P = 1 for every sentence (no information);
//  * r(e | s) = (alpha + c(e, s)) / (alpha N + c(s)) with pseudo-count alpha
//    and vocabulary size N, so a machine word never seen in training gets
//    1 / N; q starts uniform at 1 / (n_m + 1) and takes the normalised
//    expected counts; eta is the normalised weighted count of the length
//    pairs, estimated once before EM.

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace clicker::learner::language {

using Tokens = std::vector<std::string>;

// One training example: a tokenised command and the machine sentences it may
// express, each with its weight (the learner's belief that it is meant).
struct WeightedSentence {
    Tokens sentence;
    double weight = 0.0;

    friend bool operator==(const WeightedSentence&, const WeightedSentence&) = default;
};

struct TrainingExample {
    Tokens command;
    std::vector<WeightedSentence> sentences;

    friend bool operator==(const TrainingExample&, const TrainingExample&) = default;
};

// Everything the model knows, as plain data (for storage and audits).
struct Ibm2Parameters {
    double pseudo_count = 0.1;
    std::set<std::string> vocabulary;                          // natural words seen in training
    std::map<std::pair<std::size_t, std::size_t>, double> length; // (n_m, n_e) -> eta(n_e | n_m)
    // (n_m, n_e) -> q(j | i, n_m, n_e) at [(i - 1) * (n_m + 1) + j], i = 1..n_e, j = 0..n_m
    std::map<std::pair<std::size_t, std::size_t>, std::vector<double>> alignment;
    std::map<std::pair<std::string, std::string>, double> word_counts; // (natural, machine) -> c(e, s)
    std::map<std::string, double> machine_counts;                       // machine -> c(s)

    friend bool operator==(const Ibm2Parameters&, const Ibm2Parameters&) = default;
};

// The null word at machine position 0 (the study code's spelling).
inline constexpr const char* null_word = "######";

class Ibm2Model {
public:
    // Untrained: P(e | m) = 1 for every pair.
    explicit Ibm2Model(double pseudo_count = 0.1);
    // Throws std::invalid_argument for inconsistent parameters (negative
    // values, alignment tables of the wrong size, pseudo-count <= 0).
    explicit Ibm2Model(Ibm2Parameters parameters);

    // Re-estimates every parameter from `data` (uniform start, `iterations`
    // EM rounds). Throws std::invalid_argument for an empty command, an
    // empty sentence or a weight <= 0 or not finite.
    void train(const std::vector<TrainingExample>& data, int iterations);

    [[nodiscard]] double probability(const Tokens& machine, const Tokens& command) const;

    // r(e | s); 0 for a natural word outside the vocabulary.
    [[nodiscard]] double word_probability(const std::string& natural, const std::string& machine) const;
    // q(j | i, n_m, n_e); 0 for a length pair never trained.
    [[nodiscard]] double alignment_probability(std::size_t j, std::size_t i, std::size_t n_m, std::size_t n_e) const;
    // eta(n_e | n_m); 0 for a pair never seen.
    [[nodiscard]] double length_probability(std::size_t n_e, std::size_t n_m) const;

    [[nodiscard]] const Ibm2Parameters& parameters() const noexcept { return p_; }

private:
    // Hash lookups for word_probability(): searching the string-pair map was
    // most of a prior's cost. Rebuilt whenever the parameters change.
    struct WordIndex {
        WordIndex() = default;
        explicit WordIndex(const Ibm2Parameters& p);
        std::unordered_map<std::string, std::size_t> natural; // the vocabulary
        std::unordered_map<std::string, std::size_t> machine; // every machine word counted
        std::vector<double> joint;                            // c(e, s) at [e * machine.size() + s]
        std::vector<double> single;                           // c(s)
    };

    Ibm2Parameters p_;
    WordIndex index_;
};

} // namespace clicker::learner::language
