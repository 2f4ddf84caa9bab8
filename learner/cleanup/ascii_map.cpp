#include "learner/cleanup/ascii_map.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <stdexcept>

namespace clicker::learner::cleanup {

namespace {

std::string colour_of(char letter)
{
    switch (letter) {
    case 'r': return "red";
    case 'g': return "green";
    case 'b': return "blue";
    case 'y': return "yellow";
    case 'm': return "magenta";
    default: return std::string(1, letter);
    }
}

} // namespace

Layout layout_from_ascii(const std::vector<std::string>& rows_top_first, std::string_view room_letters)
{
    if (rows_top_first.empty() || rows_top_first.front().empty()) {
        throw std::invalid_argument("ascii map: empty");
    }
    const int height = static_cast<int>(rows_top_first.size());
    const int width = static_cast<int>(rows_top_first.front().size());
    const auto at = [&](int x, int y) {
        return rows_top_first[static_cast<std::size_t>(height - 1 - y)][static_cast<std::size_t>(x)];
    };
    for (const std::string& row : rows_top_first) {
        if (static_cast<int>(row.size()) != width) {
            throw std::invalid_argument("ascii map: rows differ in length");
        }
    }

    Layout layout;
    layout.width = width;
    layout.height = height;
    std::map<int, Block> blocks;
    bool agent_seen = false;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const char c = at(x, y);
            if (c == '+') {
                layout.doors.push_back(Door{"door" + std::to_string(layout.doors.size()), Rect{x, x, y, y}});
            } else if (c == 'A') {
                if (agent_seen) {
                    throw std::invalid_argument("ascii map: two agents");
                }
                agent_seen = true;
                layout.agent.x = x;
                layout.agent.y = y;
            } else if (std::isdigit(static_cast<unsigned char>(c)) != 0) {
                const int index = c - '0';
                if (blocks.count(index) != 0) {
                    throw std::invalid_argument(std::string("ascii map: block ") + c + " drawn twice");
                }
                blocks[index] = Block{"block" + std::to_string(index), "red", "chair", x, y};
            } else if (c != '#' && c != ' ' && room_letters.find(c) == std::string_view::npos) {
                throw std::invalid_argument(std::string("ascii map: unknown character '") + c + "'");
            }
        }
    }
    if (!agent_seen) {
        throw std::invalid_argument("ascii map: no agent 'A'");
    }

    // A room is a 4-connected region of floor (letters, agent, blocks; walls
    // and doors separate regions) grown by one cell for its walls.
    const auto floor = [&](int x, int y) {
        const char c = at(x, y);
        return c != '#' && c != '+' && c != ' ';
    };
    std::vector<std::optional<Rect>> rects(room_letters.size());
    std::vector<char> visited(static_cast<std::size_t>(width * height), 0);
    for (int y0 = 0; y0 < height; ++y0) {
        for (int x0 = 0; x0 < width; ++x0) {
            if (!floor(x0, y0) || visited[static_cast<std::size_t>(y0 * width + x0)] != 0) {
                continue;
            }
            Rect box{x0, x0, y0, y0};
            char letter = 0;
            std::vector<std::pair<int, int>> stack{{x0, y0}};
            visited[static_cast<std::size_t>(y0 * width + x0)] = 1;
            while (!stack.empty()) {
                const auto [x, y] = stack.back();
                stack.pop_back();
                box = Rect{std::min(box.left, x), std::max(box.right, x), std::min(box.bottom, y),
                           std::max(box.top, y)};
                const char c = at(x, y);
                if (room_letters.find(c) != std::string_view::npos) {
                    if (letter != 0 && letter != c) {
                        throw std::invalid_argument(std::string("ascii map: letters '") + letter + "' and '" + c +
                                                    "' share one region");
                    }
                    letter = c;
                }
                const int nx[4] = {x + 1, x - 1, x, x};
                const int ny[4] = {y, y, y + 1, y - 1};
                for (int k = 0; k < 4; ++k) {
                    if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < width && ny[k] < height && floor(nx[k], ny[k]) &&
                        visited[static_cast<std::size_t>(ny[k] * width + nx[k])] == 0) {
                        visited[static_cast<std::size_t>(ny[k] * width + nx[k])] = 1;
                        stack.emplace_back(nx[k], ny[k]);
                    }
                }
            }
            if (letter == 0) {
                throw std::invalid_argument("ascii map: a floor region has no room letter");
            }
            const std::size_t r = room_letters.find(letter);
            if (rects[r]) {
                throw std::invalid_argument(std::string("ascii map: letter '") + letter + "' drawn in two regions");
            }
            rects[r] = Rect{box.left - 1, box.right + 1, box.bottom - 1, box.top + 1};
        }
    }
    for (std::size_t r = 0; r < rects.size(); ++r) {
        if (!rects[r]) {
            throw std::invalid_argument(std::string("ascii map: room letter '") + room_letters[r] + "' not drawn");
        }
        layout.rooms.push_back(Room{"room" + std::to_string(r), colour_of(room_letters[r]), *rects[r]});
    }
    int expected = 0;
    for (const auto& [index, block] : blocks) {
        if (index != expected++) {
            throw std::invalid_argument("ascii map: block digits must be 0..n-1");
        }
        layout.blocks.push_back(block);
    }

    const CleanupWorld world(layout);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            bool wall = false;
            for (std::size_t r = 0; r < layout.rooms.size(); ++r) {
                wall = wall || world.wall_at(r, x, y);
            }
            if (wall != (at(x, y) == '#')) {
                throw std::invalid_argument("ascii map: cell (" + std::to_string(x) + ", " + std::to_string(y) +
                                            ") is drawn " + (wall ? "open but is a wall" : "as wall but is open"));
            }
        }
    }
    return layout;
}

std::vector<std::string> to_ascii(const CleanupWorld& world, const Positions& p)
{
    const Layout& layout = world.layout();
    std::vector<std::string> rows(static_cast<std::size_t>(layout.height),
                                  std::string(static_cast<std::size_t>(layout.width), ' '));
    for (int y = 0; y < layout.height; ++y) {
        std::string& row = rows[static_cast<std::size_t>(layout.height - 1 - y)];
        for (int x = 0; x < layout.width; ++x) {
            char c = ' ';
            if (world.door_containing(x, y)) {
                c = '+';
            } else if (const auto room = world.room_containing(x, y)) {
                c = layout.rooms[*room].color.empty() ? '.' : layout.rooms[*room].color.front();
            } else if (world.room_containing_closed(x, y)) {
                c = '#';
            }
            if (p.agent_x == x && p.agent_y == y) {
                c = 'A';
            }
            for (std::size_t b = 0; b < p.block_x.size() && b < 10; ++b) {
                if (p.block_x[b] == x && p.block_y[b] == y) {
                    c = static_cast<char>('0' + b);
                }
            }
            row[static_cast<std::size_t>(x)] = c;
        }
    }
    return rows;
}

} // namespace clicker::learner::cleanup
