#include "server/training/block_spec.hpp"

#include "learner/cleanup/cleanup_world.hpp"
#include "server/study/unknown_keys.hpp"

#include <cmath>
#include <set>

namespace clicker::training {

namespace {

using nlohmann::json;

// Reads fields of one object, recording every problem with its path.
class Reader {
public:
    Reader(std::vector<study::StudyError>& errors, std::string path) : errors_(errors), path_(std::move(path)) {}

    void fail(const std::string& key, std::string message) const
    {
        errors_.push_back({key.empty() ? path_ : path_ + "/" + key, std::move(message)});
    }
    [[nodiscard]] std::string at(const std::string& key) const { return path_ + "/" + key; }

    const json* find(const json& obj, const std::string& key) const
    {
        const auto it = obj.find(key);
        return it == obj.end() ? nullptr : &*it;
    }

    std::optional<std::string> text(const json& obj, const std::string& key, bool required,
                                    const char* expected = "a non-empty string") const
    {
        const json* v = find(obj, key);
        if (!v) {
            if (required) {
                fail(key, std::string("missing; expected ") + expected);
            }
            return std::nullopt;
        }
        if (!v->is_string() || v->get_ref<const std::string&>().empty()) {
            fail(key, std::string("expected ") + expected);
            return std::nullopt;
        }
        return v->get<std::string>();
    }

    std::optional<double> number(const json& obj, const std::string& key, double lo, double hi) const
    {
        const json* v = find(obj, key);
        if (!v) {
            return std::nullopt;
        }
        if (!v->is_number() || !std::isfinite(v->get<double>()) || v->get<double>() < lo || v->get<double>() > hi) {
            fail(key, "expected a number from " + format(lo) + " to " + format(hi));
            return std::nullopt;
        }
        return v->get<double>();
    }

    std::optional<int> whole(const json& obj, const std::string& key, int lo, int hi) const
    {
        const json* v = find(obj, key);
        if (!v) {
            return std::nullopt;
        }
        if (!v->is_number_integer() || v->get<std::int64_t>() < lo || v->get<std::int64_t>() > hi) {
            fail(key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
            return std::nullopt;
        }
        return static_cast<int>(v->get<std::int64_t>());
    }

    std::optional<bool> boolean(const json& obj, const std::string& key) const
    {
        const json* v = find(obj, key);
        if (!v) {
            return std::nullopt;
        }
        if (!v->is_boolean()) {
            fail(key, "expected true or false");
            return std::nullopt;
        }
        return v->get<bool>();
    }

    const json* object(const json& obj, const std::string& key, bool required) const
    {
        const json* v = find(obj, key);
        if (!v) {
            if (required) {
                fail(key, "missing; expected an object");
            }
            return nullptr;
        }
        if (!v->is_object()) {
            fail(key, "expected an object");
            return nullptr;
        }
        return v;
    }

    void unknown_keys(const json& obj, const std::set<std::string>& known) const
    {
        for (const auto& [key, value] : obj.items()) {
            if (!known.contains(key) && !study::is_comment_key(key)) {
                fail(key, study::unknown_key_message(key, known));
            }
        }
    }

private:
    static std::string format(double x)
    {
        std::string s = std::to_string(x);
        while (s.size() > 1 && s.back() == '0') {
            s.pop_back();
        }
        if (!s.empty() && s.back() == '.') {
            s.pop_back();
        }
        return s;
    }

    std::vector<study::StudyError>& errors_;
    std::string path_;
};

template <typename E>
std::optional<E> choice(const Reader& r, const json& obj, const std::string& key,
                        const std::vector<std::pair<const char*, E>>& options, std::optional<E> fallback)
{
    std::string expected = "one of";
    for (std::size_t i = 0; i < options.size(); ++i) {
        expected += std::string(i ? ", \"" : " \"") + options[i].first + "\"";
    }
    const auto name = r.text(obj, key, !fallback, expected.c_str());
    if (!name) {
        return r.find(obj, key) ? std::nullopt : fallback;
    }
    for (const auto& [n, value] : options) {
        if (*name == n) {
            return value;
        }
    }
    r.fail(key, "expected " + expected);
    return std::nullopt;
}

bool valid_key_name(const std::string& key)
{
    // KeyboardEvent.key, lower case: one letter or digit, or a named key.
    static const std::set<std::string> named = {"enter", " ", "arrowup", "arrowdown", "arrowleft", "arrowright"};
    return (key.size() == 1 && ((key[0] >= 'a' && key[0] <= 'z') || (key[0] >= '0' && key[0] <= '9'))) ||
           named.contains(key);
}

void parse_learner(const Reader& outer, const json& obj, LearnerSpec& out, std::vector<study::StudyError>& errors)
{
    const Reader r(errors, outer.at("learner"));
    r.unknown_keys(obj, {"type", "policy", "strategies", "task_prior", "strategy_prior", "strategy_prior_from", "alpha",
                         "gamma", "epsilon", "script"});
    const auto kind = choice<LearnerKind>(r, obj, "type",
                                          {{"goal_sabl", LearnerKind::goal_sabl},
                                           {"contextual_sabl", LearnerKind::contextual_sabl},
                                           {"isabl", LearnerKind::isabl},
                                           {"m0", LearnerKind::m0},
                                           {"m+0", LearnerKind::m_plus0},
                                           {"tamer", LearnerKind::tamer},
                                           {"coach", LearnerKind::coach},
                                           {"q_sfra", LearnerKind::q_sfra},
                                           {"q_sfaa", LearnerKind::q_sfaa},
                                           {"scripted", LearnerKind::scripted}},
                                          std::nullopt);
    if (kind) {
        out.kind = *kind;
    }
    if (auto p = choice<PolicyMode>(r, obj, "policy",
                                    {{"exact", PolicyMode::exact}, {"burlap-2015", PolicyMode::burlap_2015}},
                                    PolicyMode::exact)) {
        out.policy = *p;
    }
    if (const json* s = r.find(obj, "strategies")) {
        if (!s->is_array() || s->empty()) {
            r.fail("strategies", "expected a non-empty array of {name, mu_plus, mu_minus, epsilon, prior}");
        } else {
            double total = 0.0;
            std::set<std::string> names;
            for (std::size_t i = 0; i < s->size(); ++i) {
                const Reader e(errors, r.at("strategies/" + std::to_string(i)));
                const json& item = (*s)[i];
                if (!item.is_object()) {
                    e.fail("", "expected an object {name, mu_plus, mu_minus, epsilon, prior}");
                    continue;
                }
                e.unknown_keys(item, {"name", "mu_plus", "mu_minus", "epsilon", "prior"});
                StrategySpec spec;
                spec.name = e.text(item, "name", true).value_or("");
                if (!spec.name.empty() && !names.insert(spec.name).second) {
                    e.fail("name", "another strategy already has this name");
                }
                spec.mu_plus = e.number(item, "mu_plus", 0.0, 0.999).value_or(spec.mu_plus);
                spec.mu_minus = e.number(item, "mu_minus", 0.0, 0.999).value_or(spec.mu_minus);
                spec.epsilon = e.number(item, "epsilon", 0.0, 0.499).value_or(spec.epsilon);
                if (!e.find(item, "prior")) {
                    e.fail("prior", "missing; expected a probability");
                }
                spec.prior = e.number(item, "prior", 0.0, 1.0).value_or(0.0);
                total += spec.prior;
                out.strategies.push_back(spec);
            }
            if (std::abs(total - 1.0) > 1e-6) {
                r.fail("strategies", "the strategies' priors must sum to 1 (they sum to " + std::to_string(total) + ")");
            }
        }
    }
    if (const json* tp = r.find(obj, "task_prior")) {
        const Reader t(errors, r.at("task_prior"));
        if (!tp->is_object()) {
            t.fail("", "expected an object {\"source\": \"uniform\" | \"given\" | \"language\"}");
        } else {
            t.unknown_keys(*tp, {"source", "probabilities", "dog", "pretrained", "language"});
            if (auto src = choice<TaskPriorSource>(t, *tp, "source",
                                                   {{"uniform", TaskPriorSource::uniform},
                                                    {"given", TaskPriorSource::given},
                                                    {"language", TaskPriorSource::language}},
                                                   std::nullopt)) {
                out.task_prior = *src;
            }
            if (out.task_prior == TaskPriorSource::language) {
                // Which of the participant's dogs hears the command: each dog
                // keeps its own language model across blocks (server/language).
                out.language_dog = t.text(*tp, "dog", true).value_or("");
                if (out.language_dog.empty() && tp->contains("dog")) {
                    t.fail("dog", "expected a non-empty name");
                }
                out.language_pretrained = t.text(*tp, "pretrained", false).value_or("");
            }
            if (out.task_prior == TaskPriorSource::given) {
                // A prior the language model resolved carries where it came
                // from, so the stored block says which dog's model made it.
                if (const json* lang = t.find(*tp, "language")) {
                    if (!lang->is_object() || !lang->contains("dog") || !(*lang)["dog"].is_string()) {
                        t.fail("language", "expected {\"dog\": name, ...} (written by the server)");
                    } else {
                        out.language_dog = (*lang)["dog"].get<std::string>();
                    }
                }
            }
            if (out.task_prior == TaskPriorSource::given) {
                const json* p = t.object(*tp, "probabilities", true);
                if (p) {
                    double total = 0.0;
                    for (const auto& [task, value] : p->items()) {
                        if (!value.is_number() || value.get<double>() < 0.0 || !std::isfinite(value.get<double>())) {
                            t.fail("probabilities/" + task, "expected a probability");
                            continue;
                        }
                        out.task_prior_probabilities[task] = value.get<double>();
                        total += value.get<double>();
                    }
                    if (std::abs(total - 1.0) > 1e-6) {
                        t.fail("probabilities", "must sum to 1 (they sum to " + std::to_string(total) + ")");
                    }
                }
            }
        }
    }
    if (auto p = choice<StrategyPrior>(r, obj, "strategy_prior",
                                       {{"reset", StrategyPrior::reset}, {"carry", StrategyPrior::carry}},
                                       StrategyPrior::reset)) {
        out.strategy_prior = *p;
    }
    if (const json* from = r.find(obj, "strategy_prior_from"); from && !from->is_object()) {
        r.fail("strategy_prior_from", "expected {\"phase_index\", \"attempt\"} (written by the server)");
    }
    if (out.strategy_prior == StrategyPrior::carry &&
        (out.kind != LearnerKind::goal_sabl || (out.task_prior != TaskPriorSource::language && out.language_dog.empty()))) {
        r.fail("strategy_prior", "\"carry\" needs a goal_sabl learner whose dog is named (task_prior: "
                                 "{\"source\": \"language\", \"dog\": NAME}): the prior carries from that dog's previous block");
    }
    // M-0 and M+0 default to Loftin's alpha 0.2 (rtloftin/SABL TAMERAgent); the rest to 0.1.
    const double default_alpha = out.kind == LearnerKind::m0 || out.kind == LearnerKind::m_plus0 ? 0.2 : out.alpha;
    out.alpha = r.number(obj, "alpha", 1e-6, 1.0).value_or(default_alpha);
    out.gamma = r.number(obj, "gamma", 0.0, 1.0).value_or(out.gamma);
    out.epsilon = r.number(obj, "epsilon", 0.0, 1.0).value_or(out.epsilon);
    if (const json* s = r.find(obj, "script")) {
        if (!s->is_array() || s->empty()) {
            r.fail("script", "expected a non-empty array of action names");
        } else {
            for (std::size_t i = 0; i < s->size(); ++i) {
                if (!(*s)[i].is_string()) {
                    r.fail("script/" + std::to_string(i), "expected an action name");
                } else {
                    out.script.push_back((*s)[i].get<std::string>());
                }
            }
        }
    } else if (out.kind == LearnerKind::scripted) {
        r.fail("script", "missing; a scripted learner needs its actions");
    }
}

void parse_speed(const Reader& outer, const json& obj, learner::speed::SpeedModel& m,
                 std::vector<study::StudyError>& errors)
{
    using learner::speed::SpeedKind;
    const Reader r(errors, outer.at("speed"));
    r.unknown_keys(obj, {"model", "interval_ms", "theta_f_ms", "theta_s_ms", "centre", "slope", "threshold", "entropy"});
    using learner::speed::EntropyBase;
    if (auto e = choice<EntropyBase>(r, obj, "entropy",
                                     {{"normalised", EntropyBase::normalised}, {"natural", EntropyBase::natural}},
                                     EntropyBase::normalised)) {
        m.entropy = *e;
    }
    if (auto k = choice<SpeedKind>(r, obj, "model",
                                   {{"fixed", SpeedKind::fixed},
                                    {"linear", SpeedKind::linear},
                                    {"sigmoid", SpeedKind::sigmoid},
                                    {"threshold", SpeedKind::threshold}},
                                   std::nullopt)) {
        m.kind = *k;
    }
    if (m.kind == SpeedKind::fixed && !r.find(obj, "interval_ms")) {
        r.fail("interval_ms", "missing; a fixed speed needs its interval in milliseconds");
    }
    m.fixed_interval = r.whole(obj, "interval_ms", 100, 60000).value_or(1200) / 1000.0;
    m.theta_fast = r.whole(obj, "theta_f_ms", 100, 60000).value_or(500) / 1000.0;
    m.theta_slow = r.whole(obj, "theta_s_ms", 100, 60000).value_or(2000) / 1000.0;
    // A natural entropy reaches ln |A(s)| (ln 5 = 1.61 in Cleanup), so its centre and threshold may lie above 1.
    const double h_max = m.entropy == EntropyBase::natural ? 3.0 : 1.0;
    m.sigmoid_centre = r.number(obj, "centre", 0.0, h_max).value_or(0.5);
    m.sigmoid_slope = r.number(obj, "slope", 1e-6, 1000.0).value_or(10.0);
    m.threshold = r.number(obj, "threshold", 0.0, h_max).value_or(0.1);
    if (m.theta_fast > m.theta_slow) {
        r.fail("theta_f_ms", "the fast interval must not be longer than the slow one (theta_s_ms)");
    }
}

// tutorial_prompts: [{id, when, after, text, ask, done_text, missed_text, wait_s, steps}]
void parse_prompts(const Reader& outer, const json& list, std::vector<TutorialPrompt>& out,
                   std::vector<study::StudyError>& errors)
{
    if (!list.is_array()) {
        outer.fail("tutorial_prompts", "expected an array of prompts {id, when, text, ...}");
        return;
    }
    std::set<std::string> ids;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Reader pr(errors, outer.at("tutorial_prompts/" + std::to_string(i)));
        const json& item = list[i];
        if (!item.is_object()) {
            pr.fail("", "expected a prompt object {id, when, text, ...}");
            continue;
        }
        pr.unknown_keys(item, {"id", "when", "after", "text", "ask", "done_text", "missed_text", "wait_s", "steps"});
        TutorialPrompt prompt;
        prompt.id = pr.text(item, "id", true).value_or("");
        if (!prompt.id.empty() && !ids.insert(prompt.id).second) {
            pr.fail("id", "another prompt already has this id");
        }
        if (auto w = choice<PromptWhen>(pr, item, "when",
                                        {{"start", PromptWhen::start},
                                         {"right_move", PromptWhen::right_move},
                                         {"wrong_move", PromptWhen::wrong_move},
                                         {"still", PromptWhen::still},
                                         {"goal", PromptWhen::goal},
                                         {"any", PromptWhen::any}},
                                        std::nullopt)) {
            prompt.when = *w;
        }
        if (const json* a = pr.find(item, "after")) {
            if (!a->is_array()) {
                pr.fail("after", "expected a list of earlier prompts' ids");
            } else {
                for (std::size_t k = 0; k < a->size(); ++k) {
                    if (!(*a)[k].is_string() || !ids.contains((*a)[k].get<std::string>()) ||
                        (*a)[k].get<std::string>() == prompt.id) {
                        pr.fail("after/" + std::to_string(k), "expected the id of a prompt listed before this one");
                    } else {
                        prompt.after.push_back((*a)[k].get<std::string>());
                    }
                }
            }
        }
        prompt.text = pr.text(item, "text", true).value_or("");
        if (auto a = choice<PromptAsk>(pr, item, "ask",
                                       {{"none", PromptAsk::none},
                                        {"reward", PromptAsk::reward},
                                        {"punish", PromptAsk::punish},
                                        {"nothing", PromptAsk::nothing},
                                        {"finish", PromptAsk::finish}},
                                       PromptAsk::none)) {
            prompt.ask = *a;
        }
        prompt.done_text = pr.text(item, "done_text", false).value_or("");
        prompt.missed_text = pr.text(item, "missed_text", false).value_or("");
        prompt.wait_s = pr.whole(item, "wait_s", 3, 600).value_or(prompt.wait_s);
        prompt.steps = pr.whole(item, "steps", 1, 1000).value_or(prompt.steps);
        out.push_back(std::move(prompt));
    }
}

} // namespace

const char* prompt_ask_name(PromptAsk a)
{
    switch (a) {
    case PromptAsk::none: return "none";
    case PromptAsk::reward: return "reward";
    case PromptAsk::punish: return "punish";
    case PromptAsk::nothing: return "nothing";
    case PromptAsk::finish: return "finish";
    }
    return "none";
}

const std::set<std::string>& block_label_keys()
{
    static const std::set<std::string> keys{
        "reward", "punish", "finish",     "reward_sent",     "punish_sent", "finish_sent", "up",        "down",
        "left",   "right",  "suggest",    "suggestion_sent", "keys",        "paused",      "continue",  "block",
        "of",     "step",   "connecting", "reconnecting",    "ended",       "focus_hint",  "round_win", "round_loss",
        // the Finish confirmation, the pause reasons, progress and the tutorial (issue 15)
        "finish_title", "finish_question", "finish_confirm", "finish_cancel", "finish_locked_steps",
        "finish_locked_seconds", "paused_blur", "paused_focus", "paused_hidden", "progress", "tutorial",
        "verification", "waiting", "saving"};
    return keys;
}

const char* domain_name(Domain d)
{
    switch (d) {
    case Domain::cleanup: return "cleanup";
    case Domain::chase: return "chase";
    case Domain::sokoban: return "sokoban";
    }
    return "?";
}

const char* learner_kind_name(LearnerKind k)
{
    switch (k) {
    case LearnerKind::goal_sabl: return "goal_sabl";
    case LearnerKind::contextual_sabl: return "contextual_sabl";
    case LearnerKind::isabl: return "isabl";
    case LearnerKind::m0: return "m0";
    case LearnerKind::m_plus0: return "m+0";
    case LearnerKind::tamer: return "tamer";
    case LearnerKind::coach: return "coach";
    case LearnerKind::q_sfra: return "q_sfra";
    case LearnerKind::q_sfaa: return "q_sfaa";
    case LearnerKind::scripted: return "scripted";
    }
    return "?";
}

BlockParse parse_block(const json& block, const std::string& json_path)
{
    BlockParse result;
    auto& errors = result.errors;
    const Reader r(errors, json_path);
    if (!block.is_object()) {
        r.fail("", "expected a training block object (docs/STUDY_FORMAT.md, \"Training blocks\")");
        return result;
    }
    r.unknown_keys(block, {"domain", "environment", "command", "target_task", "learner", "speed", "input", "keys",
                           "stop", "tutorial_prompts", "verification", "chase_sprites", "resume_grace_s", "labels"});
    BlockSpec spec;
    if (auto d = choice<Domain>(r, block, "domain",
                                {{"cleanup", Domain::cleanup}, {"chase", Domain::chase}, {"sokoban", Domain::sokoban}},
                                std::nullopt)) {
        spec.domain = *d;
    }
    spec.environment = r.text(block, "environment", spec.domain == Domain::cleanup).value_or("");
    spec.command = r.text(block, "command", false).value_or("");
    spec.target_task = r.text(block, "target_task", false).value_or("");
    if (const json* l = r.object(block, "learner", true)) {
        parse_learner(r, *l, spec.learner, errors);
    }
    if (const json* s = r.object(block, "speed", true)) {
        parse_speed(r, *s, spec.speed, errors);
    }
    if (auto m = choice<InputMode>(r, block, "input", {{"feedback", InputMode::feedback}, {"action", InputMode::action}},
                                   InputMode::feedback)) {
        spec.input = *m;
    }
    if (const json* k = r.object(block, "keys", false)) {
        const Reader kr(errors, r.at("keys"));
        kr.unknown_keys(*k, {"reward", "punish", "finish"});
        for (auto [name, slot] : {std::pair{"reward", &spec.keys.reward}, std::pair{"punish", &spec.keys.punish},
                                  std::pair{"finish", &spec.keys.finish}}) {
            if (auto key = kr.text(*k, name, false)) {
                if (!valid_key_name(*key)) {
                    kr.fail(name, "expected a lower-case letter or digit (KeyboardEvent.key), e.g. \"p\"");
                } else {
                    *slot = *key;
                }
            }
        }
        if (spec.keys.reward == spec.keys.punish || (!spec.keys.finish.empty() && (spec.keys.finish == spec.keys.reward ||
                                                                                   spec.keys.finish == spec.keys.punish))) {
            kr.fail("", "reward, punish and finish need different keys");
        }
    }
    if (const json* s = r.object(block, "stop", true)) {
        const Reader sr(errors, r.at("stop"));
        sr.unknown_keys(*s, {"finish_button", "finish_after", "max_steps", "time_limit_s", "learned"});
        spec.stop.finish_button = sr.boolean(*s, "finish_button").value_or(false);
        if (const json* f = sr.object(*s, "finish_after", false)) {
            const Reader fr(errors, sr.at("finish_after"));
            fr.unknown_keys(*f, {"steps", "seconds"});
            spec.stop.finish_after.steps = fr.whole(*f, "steps", 1, 100000).value_or(0);
            spec.stop.finish_after.seconds = fr.number(*f, "seconds", 1.0, 86400.0).value_or(0.0);
            if (!fr.find(*f, "steps") && !fr.find(*f, "seconds")) {
                fr.fail("", "expected {\"steps\": N} and/or {\"seconds\": S}");
            }
            if (!spec.stop.finish_button) {
                fr.fail("", "a minimum before \"Finish training\" needs \"finish_button\": true");
            }
        }
        spec.stop.max_steps = sr.whole(*s, "max_steps", 1, 100000);
        spec.stop.time_limit_s = sr.number(*s, "time_limit_s", 1.0, 86400.0);
        spec.stop.learned = sr.boolean(*s, "learned").value_or(false);
        if (!spec.stop.finish_button && !spec.stop.max_steps && !spec.stop.time_limit_s && !spec.stop.learned) {
            sr.fail("", "a block needs at least one stop rule (finish_button, max_steps, time_limit_s, learned)");
        }
    }
    if (const json* p = r.find(block, "tutorial_prompts")) {
        parse_prompts(r, *p, spec.tutorial_prompts, errors);
    }
    if (const json* v = r.object(block, "verification", false)) {
        const Reader vr(errors, r.at("verification"));
        vr.unknown_keys(*v, {"goal_within_steps"});
        if (!vr.find(*v, "goal_within_steps")) {
            vr.fail("goal_within_steps", "missing; expected the number of steps within which the goal must be reached");
        }
        spec.verification = VerificationRule{vr.whole(*v, "goal_within_steps", 1, 100000).value_or(1)};
    }
    if (auto s = choice<std::string>(r, block, "chase_sprites",
                                     {{"dog_rat", "dog_rat"},
                                      {"robot_battery", "robot_battery"},
                                      {"snake_bird", "snake_bird"},
                                      {"arrow_square", "arrow_square"}},
                                     std::string("dog_rat"))) {
        spec.chase_sprites = *s;
    }
    spec.resume_grace_s = r.whole(block, "resume_grace_s", 5, 3600).value_or(120);
    if (const json* l = r.object(block, "labels", false)) {
        for (const auto& [key, value] : l->items()) {
            if (!block_label_keys().contains(key) && !study::is_comment_key(key)) {
                r.fail("labels/" + key, study::unknown_key_message(key, block_label_keys()));
            } else if (!value.is_string()) {
                r.fail("labels/" + key, "expected a string");
            }
        }
        spec.labels = *l;
    } else {
        spec.labels = json::object();
    }
    for (std::size_t i = 0; i < spec.tutorial_prompts.size(); ++i) {
        const auto& p = spec.tutorial_prompts[i];
        const std::string at = "tutorial_prompts/" + std::to_string(i) + "/ask";
        if ((p.ask == PromptAsk::reward || p.ask == PromptAsk::punish) && spec.input != InputMode::feedback) {
            r.fail(at, "a block with action suggestions has no Reward or Punish to ask for");
        }
        if (p.ask == PromptAsk::finish && !spec.stop.finish_button) {
            r.fail(at, "asking for \"Finish training\" needs \"stop\": {\"finish_button\": true}");
        }
    }
    if (spec.input == InputMode::action && spec.learner.kind != LearnerKind::q_sfaa) {
        r.fail("input", "action suggestion is the input of the q_sfaa learner only");
    }
    if (spec.learner.kind == LearnerKind::q_sfaa && spec.input != InputMode::action) {
        r.fail("input", "the q_sfaa learner needs \"input\": \"action\"");
    }
    if (spec.stop.learned && (spec.domain == Domain::sokoban || spec.learner.kind == LearnerKind::scripted)) {
        r.fail("stop/learned", "the \"learned\" rule needs a learner with a target to compare (goal_sabl's MAP task, "
                               "or a chase learner's greedy policy)");
    }
    if (errors.empty()) {
        result.spec = std::move(spec);
    }
    return result;
}

} // namespace clicker::training
