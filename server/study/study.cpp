#include "server/study/study.hpp"

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout_json.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace clicker::study {

namespace {

using nlohmann::json;

constexpr int supported_format = 1;

class Checker {
public:
    std::vector<StudyError> errors;

    void fail(std::string path, std::string message) { errors.push_back({std::move(path), std::move(message)}); }

    const json* field(const json& obj, const std::string& path, const char* key, json::value_t type,
                      const char* expected, bool required = true)
    {
        const std::string here = path + "/" + key;
        const auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) {
                fail(here, std::string("missing; expected ") + expected);
            }
            return nullptr;
        }
        const bool ok = type == json::value_t::number_integer ? it->is_number_integer() : it->type() == type;
        if (!ok) {
            fail(here, std::string("expected ") + expected);
            return nullptr;
        }
        return &*it;
    }
};

std::optional<std::string> read_file(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool valid_key(const std::string& key) { return key.size() == 1 && key[0] >= 'a' && key[0] <= 'z'; }

void load_training(Checker& c, const json& doc, const std::vector<learner::cleanup::Environment>& environments, Study& study)
{
    const json* training = c.field(doc, "", "training", json::value_t::object, "an object");
    if (!training) {
        return;
    }
    TrainingBlock& block = study.training;
    if (const json* env = c.field(*training, "/training", "environment", json::value_t::string, "an environment name")) {
        block.environment = env->get<std::string>();
        bool found = false;
        for (const auto& e : environments) {
            if (e.command == block.environment) {
                block.layout = e.layout;
                found = true;
            }
        }
        if (!found && !environments.empty()) {
            c.fail("/training/environment", "no environment named '" + block.environment + "' in the environments file");
        }
    }
    if (const json* interval =
            c.field(*training, "/training", "step_interval_ms", json::value_t::number_integer, "milliseconds (100 to 60000)")) {
        const auto ms = interval->get<std::int64_t>();
        if (ms < 100 || ms > 60000) {
            c.fail("/training/step_interval_ms", "expected milliseconds from 100 to 60000");
        } else {
            block.step_interval_ms = static_cast<int>(ms);
        }
    }
    if (const json* script = c.field(*training, "/training", "scripted_actions", json::value_t::array,
                                     "a non-empty list of action names")) {
        if (script->empty()) {
            c.fail("/training/scripted_actions", "expected a non-empty list of action names");
        }
        for (std::size_t i = 0; i < script->size(); ++i) {
            const json& a = (*script)[i];
            const auto id = a.is_string() ? learner::cleanup::parse_action(a.get<std::string>()) : std::nullopt;
            if (!id) {
                c.fail("/training/scripted_actions/" + std::to_string(i),
                       "expected one of north, south, east, west, pull, noop");
            } else {
                block.scripted_actions.push_back(*id);
            }
        }
    }
    if (const json* keys = c.field(*training, "/training", "keys", json::value_t::object, "an object", false)) {
        for (const char* which : {"reward", "punish"}) {
            if (const json* k = c.field(*keys, "/training/keys", which, json::value_t::string, "one letter a-z")) {
                const std::string key = k->get<std::string>();
                if (!valid_key(key)) {
                    c.fail(std::string("/training/keys/") + which, "expected one letter a-z");
                } else {
                    (std::string(which) == "reward" ? block.reward_key : block.punish_key) = key;
                }
            }
        }
        if (block.reward_key == block.punish_key) {
            c.fail("/training/keys", "reward and punish need different keys");
        }
    }
}

} // namespace

StudyLoad load_study(const std::filesystem::path& folder)
{
    Checker c;
    const auto text = read_file(folder / "study.json");
    if (!text) {
        return {std::nullopt, {{"", "cannot read " + (folder / "study.json").string()}}};
    }
    const json doc = json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        return {std::nullopt, {{"", (folder / "study.json").string() + " is not a JSON object"}}};
    }
    Study study;
    study.folder = folder;
    if (const json* format = c.field(doc, "", "format", json::value_t::number_integer, "the format number 1")) {
        if (format->get<std::int64_t>() != supported_format) {
            c.fail("/format", "this clicker reads study format 1");
        }
    }
    if (const json* name = c.field(doc, "", "name", json::value_t::string, "a name of letters, digits and '-'")) {
        study.name = name->get<std::string>();
        const bool ok = !study.name.empty() && study.name.size() <= 64 &&
                        study.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-") == std::string::npos;
        if (!ok) {
            c.fail("/name", "expected 1 to 64 lower-case letters, digits and '-'");
        }
    }
    if (const json* title = c.field(doc, "", "title", json::value_t::string, "the title participants see")) {
        study.title = title->get<std::string>();
    }
    std::vector<learner::cleanup::Environment> environments;
    if (const json* file = c.field(doc, "", "environments", json::value_t::string, "a file name in the study folder")) {
        try {
            environments = learner::cleanup::load_environments(folder / file->get<std::string>());
        } catch (const std::exception& e) {
            c.fail("/environments", e.what());
        }
    }
    load_training(c, doc, environments, study);
    if (!c.errors.empty()) {
        return {std::nullopt, std::move(c.errors)};
    }
    // The script must be playable from the start: catch a study whose agent
    // would be asked to pull where it cannot.
    try {
        learner::cleanup::CleanupWorld world(study.training.layout);
        auto p = world.start();
        for (std::size_t i = 0; i < study.training.scripted_actions.size(); ++i) {
            const auto a = study.training.scripted_actions[i];
            if (!world.applicable(p, a)) {
                c.fail("/training/scripted_actions/" + std::to_string(i), "this action is not applicable at that point");
                break;
            }
            p = world.apply(p, a);
        }
    } catch (const std::exception& e) {
        c.fail("/training/environment", e.what());
    }
    if (!c.errors.empty()) {
        return {std::nullopt, std::move(c.errors)};
    }
    return {std::move(study), {}};
}

} // namespace clicker::study
