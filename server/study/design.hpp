#pragma once
// The experimental design of a study: between-subject factors, within-subject
// sequences with their order designs, and the cells balanced assignment fills.
// docs/STUDY_FORMAT.md, "Design".

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace clicker::study {

// One level of a factor, or one item of a sequence: an id and the values that
// phases reference as "$<factor>.<key>" (and "$condition.<key>" for factors).
struct Level {
    std::string id;
    nlohmann::json values = nlohmann::json::object();
};

struct BetweenFactor {
    std::string name;
    std::vector<Level> levels;
};

enum class OrderDesign { fixed, permutation, latin_square, balanced_latin_square, random };

[[nodiscard]] const char* order_design_name(OrderDesign d);

struct WithinSequence {
    std::string name;
    std::vector<Level> items;
    OrderDesign order = OrderDesign::fixed;
    // Counterbalanced orders are part of the cell; random ones are drawn per
    // participant (and per entry into the sequence) from the seed.
    [[nodiscard]] bool counterbalanced() const
    {
        return order == OrderDesign::permutation || order == OrderDesign::latin_square ||
               order == OrderDesign::balanced_latin_square;
    }
};

struct Design {
    bool balanced = true; // false: each participant's cell is drawn at random
    std::vector<BetweenFactor> between;
    std::vector<WithinSequence> within;
};

// One cell: a level per between factor, and an item order (indexes into
// items) per counterbalanced within sequence (empty for the others).
struct Cell {
    std::vector<int> levels;
    std::vector<std::vector<int>> orders;
    [[nodiscard]] nlohmann::json to_json() const;
};

// The rows of an order design over n items: every permutation (n!), a cyclic
// Latin square (n rows), or Williams' balanced Latin square (n rows for even
// n, 2n for odd n: every item precedes every other equally often).
[[nodiscard]] std::vector<std::vector<int>> order_rows(OrderDesign design, int n);

// Every cell of the design, in a fixed order (the cell index is stored).
[[nodiscard]] std::vector<Cell> enumerate_cells(const Design& design);

// A short human-readable label, e.g. "speed=fast, dog order=adaptive>constant".
[[nodiscard]] std::string cell_label(const Design& design, const Cell& cell);

} // namespace clicker::study
