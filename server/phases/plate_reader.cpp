#include "server/phases/plate_reader.hpp"

#include "server/phases/plate_digits.hpp"

#include <array>
#include <charconv>
#include <string>
#include <vector>

namespace clicker::phases {

namespace {

using nlohmann::json;

// A colour's hue as two channel differences: moving every channel by the
// same amount (the plates' lightness jitter) leaves them unchanged.
std::array<double, 2> chroma(const std::string& hex)
{
    unsigned v = 0;
    if (hex.size() == 7 && hex[0] == '#') {
        std::from_chars(hex.data() + 1, hex.data() + 7, v, 16);
    }
    const double r = (v >> 16) & 255;
    const double g = (v >> 8) & 255;
    const double b = v & 255;
    return {r - g, b - g};
}

double distance2(const std::array<double, 2>& a, const std::array<double, 2>& b)
{
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
}

// Two groups of colours by hue (2-means from the two most different colours).
std::vector<int> hue_groups(const std::vector<std::array<double, 2>>& colours)
{
    std::vector<int> group(colours.size(), 0);
    if (colours.size() < 2) {
        return group;
    }
    std::array<std::array<double, 2>, 2> centre{colours[0], colours[1]};
    double widest = -1.0;
    for (std::size_t i = 0; i < colours.size(); ++i) {
        for (std::size_t j = i + 1; j < colours.size(); ++j) {
            if (const double d = distance2(colours[i], colours[j]); d > widest) {
                widest = d;
                centre = {colours[i], colours[j]};
            }
        }
    }
    for (int round = 0; round < 10; ++round) {
        std::array<std::array<double, 2>, 2> sum{};
        std::array<int, 2> count{};
        for (std::size_t i = 0; i < colours.size(); ++i) {
            group[i] = distance2(colours[i], centre[1]) < distance2(colours[i], centre[0]) ? 1 : 0;
            sum[static_cast<std::size_t>(group[i])][0] += colours[i][0];
            sum[static_cast<std::size_t>(group[i])][1] += colours[i][1];
            ++count[static_cast<std::size_t>(group[i])];
        }
        for (std::size_t k = 0; k < 2; ++k) {
            if (count[k] > 0) {
                centre[k] = {sum[k][0] / count[k], sum[k][1] / count[k]};
            }
        }
    }
    return group;
}

} // namespace

std::optional<int> read_plate(const json& plate)
{
    const json colours = plate.value("colours", json::array());
    const json dots = plate.value("dots", json::array());
    if (!colours.is_array() || !dots.is_array() || dots.empty()) {
        return std::nullopt;
    }
    std::vector<std::array<double, 2>> hues;
    for (const auto& c : colours) {
        hues.push_back(chroma(c.is_string() ? c.get<std::string>() : std::string()));
    }
    const std::vector<int> group = hue_groups(hues);
    const double scale = plate_units / plate.value("size", plate_units);
    std::optional<int> best;
    double best_fit = 0.0;
    for (int digit = 1; digit <= 9; ++digit) {
        for (int figure = 0; figure < 2; ++figure) {
            std::size_t agree = 0;
            for (const auto& d : dots) {
                const auto c = d.at(3).get<std::size_t>();
                const bool in_figure = c < group.size() && group[c] == figure;
                agree += in_figure == on_digit(digit, d.at(0).get<double>() * scale, d.at(1).get<double>() * scale);
            }
            const double fit = static_cast<double>(agree) / static_cast<double>(dots.size());
            if (fit > best_fit) {
                best_fit = fit;
                best = digit;
            }
        }
    }
    // A clear figure fits its digit almost dot for dot.
    return best_fit >= 0.95 ? best : std::nullopt;
}

} // namespace clicker::phases
