#pragma once
// One dog's command-language model (LAMBDAS, RSS 2015): the task prior a
// command gives in a state, and weakly supervised learning from the task
// posterior a training block ended with.
//
//   prior:  P(t | e, s) ∝ sum_l sum_c P(l|s) P(t|s,l) P(c|s,l,t) P(e | m(l,c))
//   learn:  the block's semantic sentences m(l,c) weighted by
//           sum_t P_post(t) P(c|s,l,t), weights <= threshold dropped, are
//           appended to the dataset as one example for the command; IBM
//           Model 2 is re-estimated on the whole dataset from a uniform start.
//
// A fresh model has no data, and its prior is the task model alone
// (P(l|s) P(t|s,l)). Serialise after every block to store or audit the
// model; deserialise(serialise()) gives an equal model.

#include "learner/cleanup/layout.hpp"
#include "learner/language/ibm2.hpp"
#include "learner/language/task_model.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::learner::language {

struct LanguageModelOptions {
    int em_iterations = 10;           // the study code's runEMManually(10)
    double pseudo_count = 0.1;        // word-count pseudo-count
    double weight_threshold = 5e-5;   // sentences with weight <= this are not learned from
    std::size_t max_components = 12;  // binding-constraint size cap (TaskModule)

    friend bool operator==(const LanguageModelOptions&, const LanguageModelOptions&) = default;
};

// One entry of a task distribution, named in the logs' spelling
// ("agentInRoom(agent0, room1)", "blockInRoom(block0, room2)").
struct TaskProbability {
    std::string task;
    double probability = 0.0;
};

class LanguageModel {
public:
    // Throws std::invalid_argument for em_iterations < 0, pseudo_count <= 0
    // or a negative / non-finite threshold.
    explicit LanguageModel(LanguageModelOptions options = {});

    // P(t | command, state) over task_groundings(state) (agentInRoom
    // groundings, then blockInRoom, in object order). If the model gives
    // every machine sentence probability 0 for this command, the prior falls
    // back to the task model alone. Throws std::invalid_argument if the
    // state has no task that is not already satisfied.
    [[nodiscard]] std::vector<TaskProbability> prior(std::string_view command, const cleanup::Layout& state) const;

    // Learns from one training block: its command, its start state and the
    // task posterior it ended with. The posterior must name exactly the
    // tasks of task_groundings(start) (any order) with non-negative
    // probabilities of positive sum; otherwise std::invalid_argument and the
    // model is unchanged. A command with no tokens is not learned from
    // (returns false); otherwise returns true.
    bool learn(std::string_view command, const cleanup::Layout& start, const std::vector<TaskProbability>& posterior);

    // The weighted machine sentences learn() would add, in first-seen order.
    [[nodiscard]] std::vector<WeightedSentence> semantic_sentences(const cleanup::Layout& start,
                                                                   const std::vector<TaskProbability>& posterior) const;

    [[nodiscard]] const std::vector<TrainingExample>& dataset() const noexcept { return dataset_; }
    [[nodiscard]] const Ibm2Model& translation() const noexcept { return ibm2_; }
    [[nodiscard]] const LanguageModelOptions& options() const noexcept { return options_; }

    // JSON text: {"format": "clicker-language-model/1", "options": {...},
    // "dataset": [{"command": [...], "sentences": [{"tokens": [...],
    // "weight": w}, ...]}, ...], "ibm2": {"pseudo_count": a, "vocabulary":
    // [...], "length": [[n_m, n_e, eta], ...], "alignment": [{"n_m": l,
    // "n_e": m, "q": [...]}, ...], "word_counts": [[e, s, c], ...],
    // "machine_counts": [[s, c], ...]}}. Doubles are written so that they
    // read back exactly.
    [[nodiscard]] std::string serialise() const;
    // Throws std::invalid_argument for text that is not such a document. A
    // document without "ibm2" (a study's hand-written pre-training set:
    // format, options, dataset) is trained from its dataset.
    [[nodiscard]] static LanguageModel deserialise(std::string_view text);

    // A pre-trained dog: IBM2 trained on `dataset` (commands already
    // tokenised). Throws std::invalid_argument as Ibm2Model::train does.
    [[nodiscard]] static LanguageModel from_dataset(std::vector<TrainingExample> dataset,
                                                    LanguageModelOptions options = {});

    friend bool operator==(const LanguageModel& a, const LanguageModel& b)
    {
        return a.options_ == b.options_ && a.ibm2_.parameters() == b.ibm2_.parameters() &&
               a.dataset_ == b.dataset_;
    }

private:
    LanguageModelOptions options_;
    std::vector<TrainingExample> dataset_;
    Ibm2Model ibm2_;
};

} // namespace clicker::learner::language
