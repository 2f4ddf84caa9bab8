#pragma once
// Test-local reader of the 2015 BURLAP EpisodeAnalysis files: just enough to
// replay transitions (the library's own reader belongs to learner/replay).

#include "learner/cleanup/cleanup_world.hpp"
#include "learner/cleanup/layout.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace clicker::learner::cleanup::testing {

struct LoggedState {
    Layout layout; // width/height from the rooms' extents
    Positions positions;
};

struct LoggedEpisode {
    std::vector<LoggedState> states;   // n + 1
    std::vector<std::string> actions;  // n
    std::vector<double> rewards;       // n
};

// "{color: red, name: room0, bottom: '0', ...}" -> field map.
inline std::map<std::string, std::string> parse_object(const std::string& line)
{
    const std::size_t open = line.find('{');
    const std::size_t close = line.rfind('}');
    if (open == std::string::npos || close == std::string::npos || close < open) {
        throw std::runtime_error("episode: bad object line: " + line);
    }
    std::map<std::string, std::string> fields;
    const std::string body = line.substr(open + 1, close - open - 1);
    std::size_t pos = 0;
    while (pos < body.size()) {
        std::size_t end = body.find(", ", pos);
        if (end == std::string::npos) {
            end = body.size();
        }
        const std::string item = body.substr(pos, end - pos);
        const std::size_t colon = item.find(": ");
        if (colon == std::string::npos) {
            throw std::runtime_error("episode: bad field: " + item);
        }
        std::string value = item.substr(colon + 2);
        if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'') {
            value = value.substr(1, value.size() - 2);
        }
        fields[item.substr(0, colon)] = value;
        pos = end + 2;
    }
    return fields;
}

inline LoggedState parse_state(const std::vector<std::string>& object_lines)
{
    LoggedState s;
    for (const std::string& line : object_lines) {
        auto f = parse_object(line);
        const std::string& cls = f.at("class");
        if (cls == "room") {
            s.layout.rooms.push_back(Room{f.at("name"), f.at("color"),
                                          Rect{std::stoi(f.at("left")), std::stoi(f.at("right")),
                                               std::stoi(f.at("bottom")), std::stoi(f.at("top"))}});
        } else if (cls == "door") {
            s.layout.doors.push_back(Door{f.at("name"), Rect{std::stoi(f.at("left")), std::stoi(f.at("right")),
                                                             std::stoi(f.at("bottom")), std::stoi(f.at("top"))}});
        } else if (cls == "block") {
            s.layout.blocks.push_back(
                Block{f.at("name"), f.at("color"), f.at("shape"), std::stoi(f.at("x")), std::stoi(f.at("y"))});
            s.positions.block_x.push_back(std::stoi(f.at("x")));
            s.positions.block_y.push_back(std::stoi(f.at("y")));
        } else if (cls == "agent") {
            const auto d = parse_direction(f.at("direction"));
            if (!d) {
                throw std::runtime_error("episode: bad direction " + f.at("direction"));
            }
            s.layout.agent = Agent{f.at("name"), std::stoi(f.at("x")), std::stoi(f.at("y")), *d};
            s.positions.agent_x = s.layout.agent.x;
            s.positions.agent_y = s.layout.agent.y;
            s.positions.direction = *d;
        } else {
            throw std::runtime_error("episode: unknown class " + cls);
        }
    }
    for (const Room& r : s.layout.rooms) {
        s.layout.width = std::max(s.layout.width, r.bounds.right + 1);
        s.layout.height = std::max(s.layout.height, r.bounds.top + 1);
    }
    return s;
}

inline LoggedEpisode read_episode(const std::string& path)
{
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error("episode: cannot open " + path);
    }
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("  ", 0) == 0 && !lines.empty()) {
            lines.back() += " " + line.substr(2); // a wrapped YAML line continues the object
        } else {
            lines.push_back(line);
        }
    }
    LoggedEpisode ep;
    std::size_t i = 0;
    while (i < lines.size()) {
        if (lines[i] != "#EL#") {
            throw std::runtime_error("episode: expected #EL# at line " + std::to_string(i) + " of " + path);
        }
        ++i;
        std::vector<std::string> objects;
        while (i < lines.size() && lines[i] != "#ES#") {
            if (!lines[i].empty()) {
                objects.push_back(lines[i]);
            }
            ++i;
        }
        ep.states.push_back(parse_state(objects));
        ++i; // #ES#
        if (i < lines.size() && !lines[i].empty() && lines[i] != "#EL#") {
            ep.actions.push_back(lines[i]);
            ep.rewards.push_back(std::stod(lines.at(i + 1)));
            i += 2;
        }
        while (i < lines.size() && lines[i].empty()) {
            ++i;
        }
    }
    if (ep.states.size() != ep.actions.size() + 1) {
        throw std::runtime_error("episode: " + path + " has " + std::to_string(ep.states.size()) + " states and " +
                                 std::to_string(ep.actions.size()) + " actions");
    }
    return ep;
}

} // namespace clicker::learner::cleanup::testing
