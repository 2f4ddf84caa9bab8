#include "learner/language/language_model.hpp"

#include "learner/language/tokenizer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <stdexcept>

namespace clicker::learner::language {

namespace {

using nlohmann::json;

constexpr const char* format_tag = "clicker-language-model/1";

void validate(const LanguageModelOptions& o)
{
    if (o.em_iterations < 0) {
        throw std::invalid_argument("LanguageModel: em_iterations must be >= 0");
    }
    if (!(o.pseudo_count > 0.0) || !std::isfinite(o.pseudo_count)) {
        throw std::invalid_argument("LanguageModel: pseudo_count must be positive and finite");
    }
    if (!(o.weight_threshold >= 0.0) || !std::isfinite(o.weight_threshold)) {
        throw std::invalid_argument("LanguageModel: weight_threshold must be non-negative and finite");
    }
}

json tokens_json(const Tokens& t)
{
    return json(t);
}

} // namespace

LanguageModel::LanguageModel(LanguageModelOptions options) : options_(options), ibm2_(options.pseudo_count)
{
    validate(options_);
}

std::vector<TaskProbability> LanguageModel::prior(std::string_view command, const cleanup::Layout& state) const
{
    const std::vector<TaskGrounding> tasks = task_groundings(state, options_.max_components);
    if (tasks.empty()) {
        throw std::invalid_argument("LanguageModel::prior: every task is already satisfied in this state");
    }
    const Tokens words = tokenize(command);
    std::map<Tokens, double> cache; // P(e | m) per distinct machine sentence
    std::vector<double> score(tasks.size(), 0.0);
    double total = 0.0;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        const TaskGrounding& t = tasks[k];
        const double p_c = 1.0 / static_cast<double>(t.constraints.size());
        for (const Constraint& c : t.constraints) {
            Tokens m = machine_sentence(t.lifted, c);
            auto it = cache.find(m);
            if (it == cache.end()) {
                const double pe = ibm2_.probability(m, words);
                it = cache.emplace(std::move(m), pe).first;
            }
            score[k] += t.lifted_probability * t.grounding_probability * p_c * it->second;
        }
        total += score[k];
    }
    if (!(total > 0.0) || !std::isfinite(total)) {
        // The command explains no sentence: the task model alone.
        total = 0.0;
        for (std::size_t k = 0; k < tasks.size(); ++k) {
            score[k] = tasks[k].lifted_probability * tasks[k].grounding_probability;
            total += score[k];
        }
    }
    std::vector<TaskProbability> out;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        out.push_back({tasks[k].name, score[k] / total});
    }
    return out;
}

std::vector<WeightedSentence> LanguageModel::semantic_sentences(const cleanup::Layout& start,
                                                                const std::vector<TaskProbability>& posterior) const
{
    const std::vector<TaskGrounding> tasks = task_groundings(start, options_.max_components);
    std::map<std::string, double> post;
    double sum = 0.0;
    for (const TaskProbability& tp : posterior) {
        if (!(tp.probability >= 0.0) || !std::isfinite(tp.probability)) {
            throw std::invalid_argument("LanguageModel: posterior probability of '" + tp.task + "' is not >= 0");
        }
        if (!post.emplace(tp.task, tp.probability).second) {
            throw std::invalid_argument("LanguageModel: task '" + tp.task + "' named twice in the posterior");
        }
        sum += tp.probability;
    }
    if (!(sum > 0.0)) {
        throw std::invalid_argument("LanguageModel: the posterior sums to 0");
    }
    if (post.size() != tasks.size()) {
        throw std::invalid_argument("LanguageModel: the posterior does not name the start state's tasks");
    }
    std::vector<WeightedSentence> out;
    std::map<Tokens, std::size_t> index;
    for (const TaskGrounding& t : tasks) {
        const auto it = post.find(t.name);
        if (it == post.end()) {
            throw std::invalid_argument("LanguageModel: the posterior has no entry for task '" + t.name + "'");
        }
        const double w = it->second / static_cast<double>(t.constraints.size());
        for (const Constraint& c : t.constraints) {
            Tokens m = machine_sentence(t.lifted, c);
            const auto [pos, inserted] = index.emplace(m, out.size());
            if (inserted) {
                out.push_back({std::move(m), 0.0});
            }
            out[pos->second].weight += w;
        }
    }
    std::vector<WeightedSentence> kept;
    for (WeightedSentence& ws : out) {
        ws.weight /= sum;
        if (ws.weight > options_.weight_threshold) {
            kept.push_back(std::move(ws));
        }
    }
    return kept;
}

bool LanguageModel::learn(std::string_view command, const cleanup::Layout& start,
                          const std::vector<TaskProbability>& posterior)
{
    TrainingExample ex;
    ex.command = tokenize(command);
    ex.sentences = semantic_sentences(start, posterior); // validates before anything changes
    if (ex.command.empty()) {
        return false;
    }
    std::vector<TrainingExample> data = dataset_;
    data.push_back(std::move(ex));
    Ibm2Model model(options_.pseudo_count);
    model.train(data, options_.em_iterations);
    dataset_ = std::move(data);
    ibm2_ = std::move(model);
    return true;
}

LanguageModel LanguageModel::from_dataset(std::vector<TrainingExample> dataset, LanguageModelOptions options)
{
    LanguageModel model(options);
    model.ibm2_.train(dataset, options.em_iterations);
    model.dataset_ = std::move(dataset);
    return model;
}

std::string LanguageModel::serialise() const
{
    json doc;
    doc["format"] = format_tag;
    doc["options"] = {{"em_iterations", options_.em_iterations},
                      {"pseudo_count", options_.pseudo_count},
                      {"weight_threshold", options_.weight_threshold},
                      {"max_components", options_.max_components}};
    json data = json::array();
    for (const TrainingExample& ex : dataset_) {
        json sentences = json::array();
        for (const WeightedSentence& ws : ex.sentences) {
            sentences.push_back({{"tokens", tokens_json(ws.sentence)}, {"weight", ws.weight}});
        }
        data.push_back({{"command", tokens_json(ex.command)}, {"sentences", std::move(sentences)}});
    }
    doc["dataset"] = std::move(data);
    const Ibm2Parameters& p = ibm2_.parameters();
    json m;
    m["pseudo_count"] = p.pseudo_count;
    m["vocabulary"] = json(std::vector<std::string>(p.vocabulary.begin(), p.vocabulary.end()));
    json length = json::array();
    for (const auto& [key, v] : p.length) {
        length.push_back({key.first, key.second, v});
    }
    m["length"] = std::move(length);
    json alignment = json::array();
    for (const auto& [key, q] : p.alignment) {
        alignment.push_back({{"n_m", key.first}, {"n_e", key.second}, {"q", q}});
    }
    m["alignment"] = std::move(alignment);
    json words = json::array();
    for (const auto& [key, c] : p.word_counts) {
        words.push_back({key.first, key.second, c});
    }
    m["word_counts"] = std::move(words);
    json machine = json::array();
    for (const auto& [key, c] : p.machine_counts) {
        machine.push_back({key, c});
    }
    m["machine_counts"] = std::move(machine);
    doc["ibm2"] = std::move(m);
    return doc.dump();
}

LanguageModel LanguageModel::deserialise(std::string_view text)
{
    try {
        const json doc = json::parse(text);
        if (doc.at("format").get<std::string>() != format_tag) {
            throw std::invalid_argument("unknown format");
        }
        const json& o = doc.at("options");
        LanguageModelOptions options;
        options.em_iterations = o.at("em_iterations").get<int>();
        options.pseudo_count = o.at("pseudo_count").get<double>();
        options.weight_threshold = o.at("weight_threshold").get<double>();
        options.max_components = o.at("max_components").get<std::size_t>();
        LanguageModel model(options);
        for (const json& ex : doc.at("dataset")) {
            TrainingExample t;
            t.command = ex.at("command").get<Tokens>();
            for (const json& ws : ex.at("sentences")) {
                t.sentences.push_back({ws.at("tokens").get<Tokens>(), ws.at("weight").get<double>()});
            }
            model.dataset_.push_back(std::move(t));
        }
        if (!doc.contains("ibm2")) {
            return from_dataset(std::move(model.dataset_), options);
        }
        const json& m = doc.at("ibm2");
        Ibm2Parameters p;
        p.pseudo_count = m.at("pseudo_count").get<double>();
        for (const json& w : m.at("vocabulary")) {
            p.vocabulary.insert(w.get<std::string>());
        }
        for (const json& e : m.at("length")) {
            p.length[{e.at(0).get<std::size_t>(), e.at(1).get<std::size_t>()}] = e.at(2).get<double>();
        }
        for (const json& e : m.at("alignment")) {
            p.alignment[{e.at("n_m").get<std::size_t>(), e.at("n_e").get<std::size_t>()}] =
                e.at("q").get<std::vector<double>>();
        }
        for (const json& e : m.at("word_counts")) {
            p.word_counts[{e.at(0).get<std::string>(), e.at(1).get<std::string>()}] = e.at(2).get<double>();
        }
        for (const json& e : m.at("machine_counts")) {
            p.machine_counts[e.at(0).get<std::string>()] = e.at(1).get<double>();
        }
        if (p.pseudo_count != options.pseudo_count) {
            throw std::invalid_argument("the model's pseudo-count differs from the options'");
        }
        model.ibm2_ = Ibm2Model(std::move(p));
        return model;
    } catch (const json::exception& e) {
        throw std::invalid_argument(std::string("LanguageModel::deserialise: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("LanguageModel::deserialise: ") + e.what());
    }
}

} // namespace clicker::learner::language
