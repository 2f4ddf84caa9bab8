#include "server/practice/practice_block.hpp"

#include "learner/sokoban/raza_layout.hpp"
#include "learner/sokoban/world.hpp"
#include "server/study/unknown_keys.hpp"

#include <set>
#include <stdexcept>

namespace clicker::practice {

namespace {

using nlohmann::json;

struct Errors {
    std::string base;
    std::vector<study::StudyError> list;
    void fail(const std::string& key, std::string message) { list.push_back({base + "/" + key, std::move(message)}); }
};

// A whole number in [low, high] at block[key], or the fallback when absent.
template <typename Int>
Int integer_in(const json& block, const std::string& key, Int low, Int high, Int fallback, Errors& e)
{
    const auto it = block.find(key);
    if (it == block.end()) {
        return fallback;
    }
    if (!it->is_number_integer() || it->get<std::int64_t>() < static_cast<std::int64_t>(low) ||
        it->get<std::int64_t>() > static_cast<std::int64_t>(high)) {
        e.fail(key, "expected a whole number from " + std::to_string(low) + " to " + std::to_string(high));
        return fallback;
    }
    return static_cast<Int>(it->get<std::int64_t>());
}

std::string text_file(const json& block, const std::string& key, Errors& e)
{
    const auto it = block.find(key);
    if (it == block.end()) {
        return {};
    }
    if (!it->is_string() || it->get<std::string>().empty()) {
        e.fail(key, "expected a text file in the study folder");
        return {};
    }
    return it->get<std::string>();
}

// {"name": "text", ...} with string values only.
json string_map(const json& block, const std::string& key, Errors& e)
{
    const auto it = block.find(key);
    if (it == block.end()) {
        return json::object();
    }
    if (!it->is_object()) {
        e.fail(key, "expected an object of strings");
        return json::object();
    }
    for (const auto& [name, value] : it->items()) {
        if (!value.is_string()) {
            e.fail(key + "/" + name, "expected a string");
        }
    }
    return *it;
}

learner::sokoban::Layout layout_of(const json& block, Errors& e)
{
    const auto it = block.find("map");
    if (it == block.end()) {
        return learner::sokoban::raza_layout();
    }
    std::string ascii;
    bool ok = it->is_array() && !it->empty() && it->size() <= 40;
    for (const auto& line : ok ? *it : json::array()) {
        if (!line.is_string() || line.get<std::string>().size() > 40) {
            ok = false;
            break;
        }
        ascii += line.get<std::string>() + "\n";
    }
    if (!ok) {
        e.fail("map", "expected a list of up to 40 map rows (strings of up to 40 cells: '#' wall, '.' floor, 'G' goal, "
                      "':' a cell where the box may start)");
        return learner::sokoban::raza_layout();
    }
    try {
        auto layout = learner::sokoban::parse_layout(ascii);
        // The world's own checks (goal, free cells), and a start to sample.
        const learner::sokoban::World world(layout);
        if (layout.box_starts.empty()) {
            e.fail("map", "the map needs at least one ':' cell, where the box may start");
        }
        return layout;
    } catch (const std::invalid_argument& ex) {
        e.fail("map", std::string("not a valid map: ") + ex.what());
    }
    return learner::sokoban::raza_layout();
}

} // namespace

bool is_practice_phase_type(std::string_view phase_type) { return practice_kind(phase_type).has_value(); }

std::optional<PracticeKind> practice_kind(std::string_view phase_type)
{
    if (phase_type == "practice_control") {
        return PracticeKind::control;
    }
    if (phase_type == "practice_feedback") {
        return PracticeKind::feedback;
    }
    return std::nullopt;
}

std::string_view method_name(PracticeMethod method) { return method == PracticeMethod::sfra ? "sfra" : "sfaa"; }

const std::set<std::string>& practice_label_keys()
{
    static const std::set<std::string> keys{
        "start",         "continue",   "north",    "south",       "east",    "west",   "wins",
        "losses",        "of",         "won",      "lost",        "blocked", "reward", "punish",
        "streak",        "correct",    "wrong",    "agent_moved", "suggest", "rate",   "control_keys",
        "feedback_keys", "focus_hint", "retrying", "passed",      "failed",  "board",
        "next_game",     "input_paused", "agent_pushed", "agent_blocked"};
    return keys;
}

PracticeBlockParse parse_practice_block(PracticeKind kind, const json& block, const std::string& json_path)
{
    Errors e{json_path, {}};
    if (!block.is_object()) {
        return {std::nullopt, {{json_path, "expected the practice block object"}}};
    }
    const std::set<std::string> common{"domain", "map", "passed_text", "labels"};
    const std::set<std::string> control{"wins", "losses"};
    const std::set<std::string> feedback{"method", "required_streak", "sequence_length", "sequence_seed", "retry_text",
                                         "keys"};
    for (const auto& [key, value] : block.items()) {
        std::set<std::string> known = kind == PracticeKind::control ? control : feedback;
        known.insert(common.begin(), common.end());
        if (!known.count(key) && !study::is_comment_key(key)) {
            e.fail(key, study::unknown_key_message(key, known) + " (in a " +
                            (kind == PracticeKind::control ? "practice_control" : "practice_feedback") + " block)");
        }
    }
    const auto domain = block.find("domain");
    if (domain == block.end() || !domain->is_string() || domain->get<std::string>() != "sokoban") {
        e.fail("domain", "expected \"sokoban\" (practice phases run Raza et al.'s Sokoban)");
    }
    PracticeBlock b;
    b.kind = kind;
    b.layout = layout_of(block, e);
    b.passed_text = text_file(block, "passed_text", e);
    b.labels = string_map(block, "labels", e);
    for (const auto& [name, value] : b.labels.items()) {
        if (!practice_label_keys().count(name) && !study::is_comment_key(name)) {
            e.fail("labels/" + name, study::unknown_key_message(name, practice_label_keys()));
        }
    }
    if (kind == PracticeKind::control) {
        b.wins = integer_in(block, "wins", 0, 20, 2, e);
        b.losses = integer_in(block, "losses", 0, 20, 2, e);
        if (b.wins + b.losses == 0) {
            e.fail("wins", "wins and losses cannot both be 0 (the phase would pass before it starts)");
        }
    } else {
        const auto method = block.find("method");
        if (method == block.end() || !method->is_string() ||
            (method->get<std::string>() != "sfra" && method->get<std::string>() != "sfaa")) {
            e.fail("method", "expected \"sfra\" (reward and punish) or \"sfaa\" (suggest an action)");
        } else {
            b.method = method->get<std::string>() == "sfra" ? PracticeMethod::sfra : PracticeMethod::sfaa;
        }
        b.required_streak = integer_in(block, "required_streak", 1, 100, 7, e);
        b.sequence_length = integer_in<std::size_t>(block, "sequence_length", 1, 1000, 50, e);
        if (block.contains("sequence_seed")) {
            const json& s = block["sequence_seed"];
            if (!s.is_number_unsigned() && !(s.is_number_integer() && s.get<std::int64_t>() >= 0)) {
                e.fail("sequence_seed", "expected a whole number >= 0");
            } else {
                b.sequence_seed = s.get<std::uint64_t>();
            }
        }
        b.retry_text = text_file(block, "retry_text", e);
        b.keys = string_map(block, "keys", e);
        for (const auto& [name, value] : b.keys.items()) {
            if (name != "reward" && name != "punish") {
                e.fail("keys/" + name, "expected only \"reward\" and \"punish\"");
            } else if (value.is_string() && (value.get<std::string>().empty() || value.get<std::string>().size() > 16)) {
                e.fail("keys/" + name, "expected a KeyboardEvent.key value in lower case");
            }
        }
        const auto key = [&](const char* name, const char* fallback) {
            const auto it = b.keys.find(name);
            return it != b.keys.end() && it->is_string() ? it->get<std::string>() : std::string(fallback);
        };
        if (key("reward", "p") == key("punish", "n")) {
            e.fail("keys", "the reward and punish keys must differ");
        }
    }
    if (!e.list.empty()) {
        return {std::nullopt, std::move(e.list)};
    }
    return {std::move(b), {}};
}

} // namespace clicker::practice
