#include "learner/cleanup/layout_json.hpp"

#include "learner/cleanup/cleanup_world.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace clicker::learner::cleanup {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& why)
{
    throw std::invalid_argument("cleanup layout json: " + where + ": " + why);
}

const json& field(const json& object, const char* key, const std::string& where)
{
    if (!object.is_object()) {
        fail(where, "expected an object");
    }
    const auto it = object.find(key);
    if (it == object.end()) {
        fail(where, std::string("missing field '") + key + "'");
    }
    return *it;
}

int integer(const json& object, const char* key, const std::string& where)
{
    const json& v = field(object, key, where);
    if (!v.is_number_integer()) {
        fail(where + "." + key, "expected an integer");
    }
    const auto value = v.get<long long>();
    if (value < -1000000 || value > 1000000) {
        fail(where + "." + key, "integer out of range");
    }
    return static_cast<int>(value);
}

std::string text(const json& object, const char* key, const std::string& where)
{
    const json& v = field(object, key, where);
    if (!v.is_string()) {
        fail(where + "." + key, "expected a string");
    }
    return v.get<std::string>();
}

const json& array(const json& object, const char* key, const std::string& where)
{
    const json& v = field(object, key, where);
    if (!v.is_array()) {
        fail(where + "." + key, "expected an array");
    }
    return v;
}

Rect rect(const json& object, const std::string& where)
{
    return Rect{integer(object, "left", where), integer(object, "right", where), integer(object, "bottom", where),
                integer(object, "top", where)};
}

json parse_text(std::string_view text_json, const std::string& where)
{
    try {
        return json::parse(text_json.begin(), text_json.end());
    } catch (const json::parse_error& e) {
        fail(where, std::string("not valid JSON: ") + e.what());
    }
}

Layout layout_of(const json& env, const std::string& where)
{
    Layout layout;
    const json& rooms = array(env, "rooms", where);
    for (std::size_t i = 0; i < rooms.size(); ++i) {
        const std::string w = where + ".rooms[" + std::to_string(i) + "]";
        layout.rooms.push_back(Room{text(rooms[i], "name", w), text(rooms[i], "color", w), rect(rooms[i], w)});
    }
    const json& doors = array(env, "doors", where);
    for (std::size_t i = 0; i < doors.size(); ++i) {
        const std::string w = where + ".doors[" + std::to_string(i) + "]";
        layout.doors.push_back(Door{text(doors[i], "name", w), rect(doors[i], w)});
    }
    const json& blocks = array(env, "blocks", where);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const std::string w = where + ".blocks[" + std::to_string(i) + "]";
        layout.blocks.push_back(Block{text(blocks[i], "name", w), text(blocks[i], "color", w),
                                      text(blocks[i], "shape", w), integer(blocks[i], "x", w),
                                      integer(blocks[i], "y", w)});
    }
    const json& agent = field(env, "agent", where);
    const std::string wa = where + ".agent";
    layout.agent.name = text(agent, "name", wa);
    layout.agent.x = integer(agent, "x", wa);
    layout.agent.y = integer(agent, "y", wa);
    if (agent.is_object() && agent.contains("direction")) {
        const std::string d = text(agent, "direction", wa);
        const auto parsed = parse_direction(d);
        if (!parsed) {
            fail(wa + ".direction", "unknown direction '" + d + "'");
        }
        layout.agent.direction = *parsed;
    }

    int extent_x = 0;
    int extent_y = 0;
    for (const Room& r : layout.rooms) {
        extent_x = std::max(extent_x, r.bounds.right + 1);
        extent_y = std::max(extent_y, r.bounds.top + 1);
    }
    layout.width = extent_x;
    layout.height = extent_y;
    if (env.contains("grid")) {
        const std::string wg = where + ".grid";
        layout.width = integer(env["grid"], "width", wg);
        layout.height = integer(env["grid"], "height", wg);
    }
    // The world validates geometry; its message gets this object's location.
    try {
        const CleanupWorld check(layout);
    } catch (const std::invalid_argument& e) {
        fail(where, e.what());
    }
    return layout;
}

Environment environment_of(const json& env, const std::string& where)
{
    Environment out;
    out.layout = layout_of(env, where);
    if (env.contains("command")) {
        out.command = text(env, "command", where);
    }
    if (env.contains("true_task")) {
        out.true_task = text(env, "true_task", where);
    }
    if (env.contains("task_hypotheses")) {
        const json& tasks = array(env, "task_hypotheses", where);
        for (std::size_t i = 0; i < tasks.size(); ++i) {
            if (!tasks[i].is_string()) {
                fail(where + ".task_hypotheses[" + std::to_string(i) + "]", "expected a string");
            }
            out.task_hypotheses.push_back(tasks[i].get<std::string>());
        }
    }
    return out;
}

} // namespace

Layout parse_layout(std::string_view environment_json)
{
    return layout_of(parse_text(environment_json, "environment"), "environment");
}

Environment parse_environment(std::string_view environment_json)
{
    return environment_of(parse_text(environment_json, "environment"), "environment");
}

std::vector<Environment> parse_environments(std::string_view file_json)
{
    const json doc = parse_text(file_json, "file");
    const json& envs = array(doc, "environments", "file");
    std::vector<Environment> out;
    for (std::size_t i = 0; i < envs.size(); ++i) {
        out.push_back(environment_of(envs[i], "environments[" + std::to_string(i) + "]"));
    }
    return out;
}

std::vector<Environment> load_environments(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw std::invalid_argument("cleanup layout json: cannot open " + file.string());
    }
    std::string text;
    char chunk[4096];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
    }
    return parse_environments(text);
}

} // namespace clicker::learner::cleanup
