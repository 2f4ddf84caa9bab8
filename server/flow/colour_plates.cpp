#include "server/flow/colour_plates.hpp"

#include "server/study/seeds.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace clicker::flow {

namespace {

using nlohmann::json;

// Figure/ground palettes. Control: dark blue figure on light orange ground
// (a large lightness difference). Red-green: reddish/orange versus
// olive/green dots of matched lightness (|dL*| <= 5.4), on the confusion
// lines of protan/deutan vision: for normal vision the mean figure and ground
// colours are dE*ab 54-71 apart (CIE 1976, sRGB), under simulated
// deuteranopia 2-6 and protanopia 13-21 (Vienot et al. 1999); the third is
// reversed (a green figure on red). Each dot's lightness is jittered by the
// page within `jitter`, so brightness gives no cue.
struct Palette {
    const char* name;
    std::vector<std::string> figure;
    std::vector<std::string> ground;
};

const Palette control_palette{"control", {"#1f3a93", "#27408b", "#1b3380"}, {"#f4c27a", "#f7d08f", "#efb865"}};

const std::vector<Palette> red_green_palettes{
    {"red-green-1", {"#d1603d", "#e07a4b", "#c9553a"}, {"#8a9a3b", "#9aa64a", "#7f9137"}},
    {"red-green-2", {"#c8745a", "#d9825f", "#bd6a52"}, {"#7fa05c", "#8eab66", "#739552"}},
    {"red-green-3", {"#6fa84a", "#7db458", "#62993f"}, {"#e27a52", "#ec8c60", "#d86e48"}},
    {"red-green-4", {"#cf7a4a", "#da8856", "#c46f42"}, {"#82a955", "#8fb562", "#769d4a"}},
};

// The digits a plate may show, and for each the digits a reader may take it
// for when dots break its strokes (closed loops and shared curves: 3, 5, 6,
// 8, 9 and 0 among themselves; 1, 4, 7; 2 with 3, 7, 8; 4 with 5 and 9; the
// misreadings a reading of the earlier plates made). A plate's wrong choices
// are never among its digit's confusions, so a misreading by shape cannot
// land on another offered answer; 0 and 1 (a thin stroke) are not shown.
constexpr std::array<int, 8> plate_digits{2, 3, 4, 5, 6, 7, 8, 9};

bool confusable(int a, int b)
{
    static const std::set<std::pair<int, int>> pairs{{0, 6}, {0, 8}, {0, 9}, {1, 4}, {1, 7}, {2, 3}, {2, 7},
                                                     {2, 8}, {3, 5}, {3, 6}, {3, 8}, {3, 9}, {4, 5}, {4, 9},
                                                     {5, 6}, {5, 8}, {5, 9}, {6, 8}, {6, 9}, {8, 9}};
    return pairs.contains({std::min(a, b), std::max(a, b)});
}

// The digit, two digits it cannot be mistaken for, in a random order, and
// "nothing / can't tell" always last.
std::vector<std::string> choices_for(int digit, std::mt19937_64& rng, const std::string& nothing)
{
    std::vector<int> others;
    for (const int d : plate_digits) {
        if (d != digit && !confusable(d, digit)) {
            others.push_back(d);
        }
    }
    std::vector<std::string> c{std::to_string(digit)};
    for (int k = 0; k < 2 && !others.empty(); ++k) {
        const std::size_t at = static_cast<std::size_t>(rng() % others.size());
        c.push_back(std::to_string(others[at]));
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(at));
    }
    for (std::size_t k = c.size(); k > 1; --k) {
        std::swap(c[k - 1], c[static_cast<std::size_t>(rng() % k)]);
    }
    c.push_back(nothing);
    return c;
}

json plate(const std::string& id, const char* kind, const Palette& p, std::mt19937_64& rng)
{
    const int digit = plate_digits[static_cast<std::size_t>(rng() % plate_digits.size())];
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
        for (std::size_t k = c.size(); k > 1; --k) {
            std::swap(c[k - 1], c[static_cast<std::size_t>(rng() % k)]);
        }
        c.push_back("nothing"); // always last, as on the plates
        swatches.push_back({{"id", "colour-" + std::to_string(i + 1)},
                            {"rgb", task_colours[i].value("rgb", "#000000")},
                            {"choices", c},
                            {"answer", task_colours[i].value("value", "")}});
    }
    return {{"plates", order}, {"swatches", swatches}};
}

json public_plates(const json& all)
{
    json out = all;
    for (auto& p : out["plates"]) {
        p.erase("answer"); // the page needs the digit to draw it; the check stays on the server
    }
    for (auto& s : out["swatches"]) {
        s.erase("answer");
    }
    return out;
}

} // namespace clicker::flow
