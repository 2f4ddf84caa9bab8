#include "server/phases/colour_plates.hpp"

#include "server/phases/plate_digits.hpp"
#include "server/study/seeds.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace clicker::phases {

namespace {

using nlohmann::json;

// Figure/ground palettes. Control: dark blue figure on light orange ground
// (a large lightness difference). Red-green: reddish/orange versus
// olive/green dots of similar lightness (confusion lines of protan/deutan
// vision); each dot's lightness is jittered by the page within `jitter`.
struct Palette {
    const char* name;
    std::vector<std::string> figure;
    std::vector<std::string> ground;
};

const Palette control_palette{"control", {"#1f3a93", "#27408b", "#1b3380"}, {"#f4c27a", "#f7d08f", "#efb865"}};

const std::vector<Palette> red_green_palettes{
    {"red-green-1", {"#d1603d", "#e07a4b", "#c9553a"}, {"#8a9a3b", "#9aa64a", "#7f9137"}},
    {"red-green-2", {"#c8745a", "#d9825f", "#bd6a52"}, {"#7fa05c", "#8eab66", "#739552"}},
    {"red-green-3", {"#9aa64a", "#a7b058", "#8e9b42"}, {"#d88a5a", "#e39b68", "#cf7f52"}},
    {"red-green-4", {"#b8865a", "#c39263", "#ad7c52"}, {"#86a86a", "#93b374", "#7b9d60"}},
};

std::vector<std::string> choices_for(int digit, std::mt19937_64& rng, const std::string& nothing)
{
    std::vector<std::string> c{std::to_string(digit)};
    while (c.size() < 3) {
        const std::string d = std::to_string(static_cast<int>(rng() % 9) + 1);
        bool dup = false;
        for (const auto& x : c) {
            dup = dup || x == d;
        }
        if (!dup) {
            c.push_back(d);
        }
    }
    c.push_back(nothing);
    for (std::size_t k = c.size(); k > 1; --k) {
        std::swap(c[k - 1], c[static_cast<std::size_t>(rng() % k)]);
    }
    return c;
}

json plate(const std::string& id, const char* kind, const Palette& p, std::mt19937_64& rng)
{
    const int digit = static_cast<int>(rng() % 9) + 1;
    return {{"id", id},
            {"kind", kind},
            {"palette", p.name},
            {"figure", p.figure},
            {"ground", p.ground},
            {"jitter", 0.06},
            {"digit", digit},
            {"layout_seed", std::to_string(rng() >> 11)},
            {"choices", choices_for(digit, rng, "nothing")},
            {"answer", std::to_string(digit)}};
}

} // namespace

json generate_plates(std::uint64_t seed, int red_green_plates, const json& task_colours)
{
    std::mt19937_64 rng(study::derive_seed(seed, "colour_vision"));
    json plates = json::array();
    plates.push_back(plate("control", "control", control_palette, rng));
    for (int i = 0; i < red_green_plates; ++i) {
        const auto& p = red_green_palettes[static_cast<std::size_t>(rng() % red_green_palettes.size())];
        plates.push_back(plate("red-green-" + std::to_string(i + 1), "red_green", p, rng));
    }
    // Plates in a random order, the control not always first.
    std::vector<json> order(plates.begin(), plates.end());
    for (std::size_t k = order.size(); k > 1; --k) {
        std::swap(order[k - 1], order[static_cast<std::size_t>(rng() % k)]);
    }
    json swatches = json::array();
    for (std::size_t i = 0; i < task_colours.size(); ++i) {
        std::vector<std::string> c;
        for (const auto& col : task_colours) {
            c.push_back(col.value("value", ""));
        }
        c.push_back("nothing");
        for (std::size_t k = c.size(); k > 1; --k) {
            std::swap(c[k - 1], c[static_cast<std::size_t>(rng() % k)]);
        }
        swatches.push_back({{"id", "colour-" + std::to_string(i + 1)},
                            {"rgb", task_colours[i].value("rgb", "#000000")},
                            {"choices", c},
                            {"answer", task_colours[i].value("value", "")}});
    }
    return {{"plates", order}, {"swatches", swatches}};
}

namespace {

std::array<int, 3> rgb_of(const std::string& hex)
{
    unsigned value = 0;
    if (hex.size() == 7 && hex[0] == '#') {
        std::from_chars(hex.data() + 1, hex.data() + 7, value, 16);
    }
    return {static_cast<int>((value >> 16) & 255), static_cast<int>((value >> 8) & 255), static_cast<int>(value & 255)};
}

// `hex` with every channel moved by `delta` of full scale (lightness, not hue).
std::string shaded(const std::string& hex, double delta)
{
    const auto c = rgb_of(hex);
    char out[8];
    const auto move = [&](int v) { return std::clamp(static_cast<int>(std::lround(v + delta * 255.0)), 0, 255); };
    std::snprintf(out, sizeof out, "#%02x%02x%02x", move(c[0]), move(c[1]), move(c[2]));
    return out;
}

// One plate as the page draws it: dots packed in a disc (plate units, 1000
// across) from the layout seed, each coloured from the figure palette where
// its centre falls on the digit and from the ground palette elsewhere, with
// its lightness jittered. The colours are one shuffled list the dots index,
// so neither the digit nor which colours are the figure is in the data: the
// page (and a participant) must see it.
json drawn_plate(const json& p)
{
    constexpr int max_dots = 900;
    constexpr int tries = 6000;
    constexpr double centre = plate_units / 2.0;
    constexpr double radius = plate_units / 2.0 - 6.0;
    constexpr double gap = 3.0;
    constexpr double grid_cell = 60.0; // > the largest two radii plus the gap
    constexpr int grid_size = static_cast<int>(plate_units / grid_cell) + 1;
    constexpr int shades = 3;          // lightness steps each side of the palette colour

    std::mt19937_64 rng(std::strtoull(p.value("layout_seed", std::string("0")).c_str(), nullptr, 10));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int digit = p.value("digit", 0);
    const double jitter = p.value("jitter", 0.0);
    const std::vector<std::string> figure = p.value("figure", std::vector<std::string>{"#000000"});
    const std::vector<std::string> ground = p.value("ground", std::vector<std::string>{"#ffffff"});

    // Every (palette colour, shade) once, in a random order.
    std::vector<std::string> colours;
    std::vector<std::size_t> figure_at;
    std::vector<std::size_t> ground_at;
    for (const auto* palette : {&figure, &ground}) {
        for (const auto& hex : *palette) {
            for (int k = -shades; k <= shades; ++k) {
                (palette == &figure ? figure_at : ground_at).push_back(colours.size());
                colours.push_back(shaded(hex, jitter * k / shades));
            }
        }
    }
    std::vector<std::size_t> order(colours.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::size_t> position(order.size());
    json shuffled = json::array();
    for (std::size_t i = 0; i < order.size(); ++i) {
        position[order[i]] = i;
        shuffled.push_back(colours[order[i]]);
    }

    struct Dot {
        double x, y, r;
    };
    std::vector<Dot> placed;
    std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(grid_size * grid_size));
    json dots = json::array();
    for (int t = 0; t < tries && placed.size() < max_dots; ++t) {
        const double r = plate_units * (0.008 + unit(rng) * 0.018);
        const double angle = unit(rng) * 2.0 * std::numbers::pi;
        const double distance = std::sqrt(unit(rng)) * (radius - r);
        const Dot d{centre + std::cos(angle) * distance, centre + std::sin(angle) * distance, r};
        const int gx = static_cast<int>(d.x / grid_cell);
        const int gy = static_cast<int>(d.y / grid_cell);
        bool overlaps = false;
        for (int ny = std::max(0, gy - 1); ny <= std::min(grid_size - 1, gy + 1) && !overlaps; ++ny) {
            for (int nx = std::max(0, gx - 1); nx <= std::min(grid_size - 1, gx + 1) && !overlaps; ++nx) {
                for (const std::size_t i : grid[static_cast<std::size_t>(ny * grid_size + nx)]) {
                    const Dot& o = placed[i];
                    const double reach = o.r + d.r + gap;
                    if ((o.x - d.x) * (o.x - d.x) + (o.y - d.y) * (o.y - d.y) < reach * reach) {
                        overlaps = true;
                        break;
                    }
                }
            }
        }
        if (overlaps) {
            continue;
        }
        grid[static_cast<std::size_t>(gy * grid_size + gx)].push_back(placed.size());
        placed.push_back(d);
        const auto& from = on_digit(digit, d.x, d.y) ? figure_at : ground_at;
        const std::size_t colour = position[from[static_cast<std::size_t>(rng() % from.size())]];
        dots.push_back({std::lround(d.x), std::lround(d.y), std::lround(d.r), colour});
    }
    return {{"id", p.value("id", "")},
            {"kind", p.value("kind", "")},
            {"choices", p.value("choices", json::array())},
            {"size", static_cast<int>(plate_units)},
            {"colours", shuffled},
            {"dots", dots}};
}

} // namespace

json public_plates(const json& all)
{
    json out = all;
    out["plates"] = json::array();
    for (const auto& p : all.value("plates", json::array())) {
        out["plates"].push_back(drawn_plate(p));
    }
    for (auto& s : out["swatches"]) {
        s.erase("answer");
    }
    return out;
}

} // namespace clicker::phases
