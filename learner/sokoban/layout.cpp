#include "learner/sokoban/layout.hpp"

#include <stdexcept>
#include <string>

namespace clicker::learner::sokoban {

bool Layout::is_wall(Cell c) const
{
    if (c.x < 0 || c.y < 0 || c.x >= width || c.y >= height)
        return true;
    return walls[static_cast<std::size_t>(c.y * width + c.x)];
}

namespace {

std::vector<std::string_view> map_lines(std::string_view ascii)
{
    std::vector<std::string_view> lines;
    std::size_t begin = 0;
    while (begin <= ascii.size()) {
        std::size_t end = ascii.find('\n', begin);
        if (end == std::string_view::npos)
            end = ascii.size();
        std::string_view line = ascii.substr(begin, end - begin);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        lines.push_back(line);
        begin = end + 1;
    }
    while (!lines.empty() && lines.front().empty())
        lines.erase(lines.begin());
    while (!lines.empty() && lines.back().empty())
        lines.pop_back();
    return lines;
}

} // namespace

Layout parse_layout(std::string_view ascii)
{
    const std::vector<std::string_view> lines = map_lines(ascii);
    if (lines.empty())
        throw std::invalid_argument("sokoban layout: empty map");
    Layout layout;
    layout.height = static_cast<int>(lines.size());
    layout.width = static_cast<int>(lines.front().size());
    layout.walls.assign(static_cast<std::size_t>(layout.width * layout.height), false);
    int goals = 0;
    for (int y = 0; y < layout.height; ++y) {
        const std::string_view line = lines[static_cast<std::size_t>(y)];
        if (static_cast<int>(line.size()) != layout.width)
            throw std::invalid_argument("sokoban layout: line " + std::to_string(y) + " has length "
                                        + std::to_string(line.size()) + ", expected "
                                        + std::to_string(layout.width));
        for (int x = 0; x < layout.width; ++x) {
            const Cell c{x, y};
            switch (line[static_cast<std::size_t>(x)]) {
            case '#':
                layout.walls[static_cast<std::size_t>(y * layout.width + x)] = true;
                break;
            case '.':
                break;
            case ':':
                layout.box_starts.push_back(c);
                break;
            case 'G':
                layout.goal = c;
                ++goals;
                break;
            case 'B':
                if (layout.box)
                    throw std::invalid_argument("sokoban layout: more than one box");
                layout.box = c;
                break;
            case 'A':
                if (layout.agent)
                    throw std::invalid_argument("sokoban layout: more than one agent");
                layout.agent = c;
                break;
            default:
                throw std::invalid_argument(std::string("sokoban layout: unknown character '")
                                            + line[static_cast<std::size_t>(x)] + "'");
            }
        }
    }
    if (goals != 1)
        throw std::invalid_argument("sokoban layout: expected exactly one goal 'G', found "
                                    + std::to_string(goals));
    return layout;
}

} // namespace clicker::learner::sokoban
