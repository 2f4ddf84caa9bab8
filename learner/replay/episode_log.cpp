#include "learner/replay/episode_log.hpp"

#include "learner/replay/text_lines.hpp"
#include "learner/replay/java_double.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace clicker::learner::replay {

namespace {

std::string trim(std::string_view s)
{
    const auto b = s.find_first_not_of(' ');
    if (b == std::string_view::npos) {
        return {};
    }
    const auto e = s.find_last_not_of(' ');
    return std::string(s.substr(b, e - b + 1));
}

// "{k: v, k: 'v', ...}" -> map (the logs never put commas inside values).
std::map<std::string, std::string> parse_flow_map(const std::string& object)
{
    std::string body = trim(object);
    if (body.size() < 2 || body.front() != '{' || body.back() != '}') {
        throw std::invalid_argument("episode log: not a flow map: '" + object + "'");
    }
    body = body.substr(1, body.size() - 2);
    std::map<std::string, std::string> fields;
    std::size_t start = 0;
    while (start <= body.size()) {
        std::size_t comma = body.find(',', start);
        if (comma == std::string::npos) {
            comma = body.size();
        }
        const std::string item = trim(std::string_view(body).substr(start, comma - start));
        const std::size_t colon = item.find(": ");
        if (colon == std::string::npos) {
            throw std::invalid_argument("episode log: bad field '" + item + "'");
        }
        std::string value = trim(std::string_view(item).substr(colon + 2));
        if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'') {
            value = value.substr(1, value.size() - 2);
        }
        fields[item.substr(0, colon)] = value;
        start = comma + 1;
    }
    return fields;
}

const std::string& field(const std::map<std::string, std::string>& m, const std::string& key)
{
    const auto it = m.find(key);
    if (it == m.end()) {
        throw std::invalid_argument("episode log: object without field '" + key + "'");
    }
    return it->second;
}

int int_field(const std::map<std::string, std::string>& m, const std::string& key)
{
    const std::string& v = field(m, key);
    std::size_t used = 0;
    int out = 0;
    try {
        out = std::stoi(v, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != v.size() || v.empty()) {
        throw std::invalid_argument("episode log: '" + key + "' is not an integer: '" + v + "'");
    }
    return out;
}

cleanup::Rect rect_of(const std::map<std::string, std::string>& m)
{
    return cleanup::Rect{int_field(m, "left"), int_field(m, "right"), int_field(m, "bottom"),
                         int_field(m, "top")};
}

cleanup::Direction direction_of(const std::string& name)
{
    if (name == "north") {
        return cleanup::Direction::north;
    }
    if (name == "south") {
        return cleanup::Direction::south;
    }
    if (name == "east") {
        return cleanup::Direction::east;
    }
    if (name == "west") {
        return cleanup::Direction::west;
    }
    throw std::invalid_argument("episode log: unknown direction '" + name + "'");
}

} // namespace

cleanup::Layout parse_logged_state(const std::vector<std::string>& lines)
{
    // Join continuation lines (two leading spaces) onto their object line.
    std::vector<std::string> objects;
    for (const std::string& line : lines) {
        if (line.rfind("- ", 0) == 0) {
            objects.push_back(line.substr(2));
        } else if (line.rfind("  ", 0) == 0 && !objects.empty()) {
            objects.back() += " " + trim(line);
        } else if (!trim(line).empty()) {
            throw std::invalid_argument("episode log: unexpected state line '" + line + "'");
        }
    }

    cleanup::Layout layout;
    bool has_agent = false;
    for (const std::string& object : objects) {
        const auto m = parse_flow_map(object);
        const std::string& cls = field(m, "class");
        if (cls == "room") {
            layout.rooms.push_back(cleanup::Room{field(m, "name"), field(m, "color"), rect_of(m)});
        } else if (cls == "door") {
            layout.doors.push_back(cleanup::Door{field(m, "name"), rect_of(m)});
        } else if (cls == "block") {
            layout.blocks.push_back(cleanup::Block{field(m, "name"), field(m, "color"), field(m, "shape"),
                                                   int_field(m, "x"), int_field(m, "y")});
        } else if (cls == "agent") {
            if (has_agent) {
                throw std::invalid_argument("episode log: two agents in one state");
            }
            layout.agent = cleanup::Agent{field(m, "name"), int_field(m, "x"), int_field(m, "y"),
                                          direction_of(field(m, "direction"))};
            has_agent = true;
        } else {
            throw std::invalid_argument("episode log: unknown class '" + cls + "'");
        }
    }
    if (!has_agent) {
        throw std::invalid_argument("episode log: state without an agent");
    }
    for (const cleanup::Room& r : layout.rooms) {
        layout.width = std::max(layout.width, r.bounds.right + 1);
        layout.height = std::max(layout.height, r.bounds.top + 1);
    }
    return layout;
}

EpisodeLog parse_episode_log(const std::string& text)
{
    const std::vector<std::string> lines = split_lines(text);
    EpisodeLog log;
    std::size_t i = 0;
    const auto skip_blank = [&]() {
        while (i < lines.size() && trim(lines[i]).empty()) {
            ++i;
        }
    };

    skip_blank();
    while (i < lines.size()) {
        if (lines[i] != "#EL#") {
            throw std::invalid_argument("episode log: expected #EL#, got '" + lines[i] + "'");
        }
        ++i;
        std::vector<std::string> state_lines;
        while (i < lines.size() && lines[i] != "#ES#") {
            state_lines.push_back(lines[i]);
            ++i;
        }
        if (i == lines.size()) {
            throw std::invalid_argument("episode log: state without #ES#");
        }
        ++i;
        log.states.push_back(parse_logged_state(state_lines));

        skip_blank();
        if (i == lines.size()) {
            break; // the last state has no action
        }
        if (i + 1 >= lines.size()) {
            throw std::invalid_argument("episode log: action without reward");
        }
        log.actions.push_back(trim(lines[i]));
        log.rewards.push_back(parse_java_double(trim(lines[i + 1])));
        i += 2;
        skip_blank();
        if (i == lines.size()) {
            throw std::invalid_argument("episode log: step without a next state");
        }
    }
    if (log.states.empty()) {
        throw std::invalid_argument("episode log: no state");
    }
    return log;
}

EpisodeLog read_episode_log(std::istream& in)
{
    return parse_episode_log(read_command(in));
}

std::vector<std::vector<double>> read_feedback_log(std::istream& in)
{
    std::vector<std::vector<double>> steps;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<double> presses;
        std::istringstream words(line);
        std::string word;
        while (words >> word) {
            presses.push_back(parse_java_double(word));
        }
        steps.push_back(std::move(presses));
    }
    return steps;
}

std::string read_command(std::istream& in)
{
    std::string out;
    char buf[4096];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        out.append(buf, static_cast<std::size_t>(in.gcount()));
    }
    return out;
}

} // namespace clicker::learner::replay
