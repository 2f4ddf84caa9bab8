#include "server/study/design.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace clicker::study;

namespace {

// Every item appears once per row and once per position (a Latin square).
void expect_latin(const std::vector<std::vector<int>>& rows, int n, int copies)
{
    for (const auto& row : rows) {
        EXPECT_EQ(std::set<int>(row.begin(), row.end()).size(), static_cast<std::size_t>(n));
    }
    for (int pos = 0; pos < n; ++pos) {
        std::vector<int> count(static_cast<std::size_t>(n), 0);
        for (const auto& row : rows) {
            ++count[static_cast<std::size_t>(row[static_cast<std::size_t>(pos)])];
        }
        for (const int c : count) {
            EXPECT_EQ(c, copies) << "position " << pos;
        }
    }
}

} // namespace

TEST(Design, PermutationsAreAllOrdersOnce)
{
    const auto rows = order_rows(OrderDesign::permutation, 4);
    EXPECT_EQ(rows.size(), 24u);
    EXPECT_EQ(std::set<std::vector<int>>(rows.begin(), rows.end()).size(), 24u);
    expect_latin(rows, 4, 6);
}

TEST(Design, LatinSquaresPutEveryItemOncePerPosition)
{
    for (int n = 2; n <= 7; ++n) {
        const auto rows = order_rows(OrderDesign::latin_square, n);
        EXPECT_EQ(rows.size(), static_cast<std::size_t>(n));
        expect_latin(rows, n, 1);
    }
}

TEST(Design, BalancedLatinSquaresBalanceImmediateSuccession)
{
    for (int n = 2; n <= 7; ++n) {
        const auto rows = order_rows(OrderDesign::balanced_latin_square, n);
        const int copies = n % 2 == 0 ? 1 : 2;
        EXPECT_EQ(rows.size(), static_cast<std::size_t>(n * copies));
        expect_latin(rows, n, copies);
        // Every ordered pair (a directly before b) occurs equally often.
        std::map<std::pair<int, int>, int> pairs;
        for (const auto& row : rows) {
            for (int i = 0; i + 1 < n; ++i) {
                ++pairs[{row[static_cast<std::size_t>(i)], row[static_cast<std::size_t>(i + 1)]}];
            }
        }
        EXPECT_EQ(pairs.size(), static_cast<std::size_t>(n * (n - 1))) << "n=" << n;
        for (const auto& [pair, count] : pairs) {
            EXPECT_EQ(count, copies) << "n=" << n << " pair " << pair.first << ">" << pair.second;
        }
    }
}

TEST(Design, CellsCrossBetweenLevelsWithCounterbalancedOrders)
{
    Design d;
    d.between.push_back({"constant", {{"fast", {}}, {"slow", {}}}});
    d.between.push_back({"adaptive", {{"plain", {}}, {"instructed", {}}}});
    d.within.push_back({"dog", {{"constant", {}}, {"adaptive", {}}}, OrderDesign::permutation});
    d.within.push_back({"environment", {{"a", {}}, {"b", {}}, {"c", {}}}, OrderDesign::random});
    const auto cells = enumerate_cells(d);
    EXPECT_EQ(cells.size(), 8u); // 2 x 2 x 2 orders; the random sequence adds no cells
    std::set<std::string> labels;
    for (const auto& c : cells) {
        labels.insert(cell_label(d, c));
    }
    EXPECT_EQ(labels.size(), 8u);
    EXPECT_EQ(cell_label(d, cells[0]), "constant=fast, adaptive=plain, dog order=constant>adaptive");
}
