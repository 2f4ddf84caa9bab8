#include "server/study/design.hpp"

#include <algorithm>
#include <numeric>

namespace clicker::study {

const char* order_design_name(OrderDesign d)
{
    switch (d) {
    case OrderDesign::fixed: return "fixed";
    case OrderDesign::permutation: return "permutation";
    case OrderDesign::latin_square: return "latin_square";
    case OrderDesign::balanced_latin_square: return "balanced_latin_square";
    case OrderDesign::random: return "random";
    }
    return "fixed";
}

nlohmann::json Cell::to_json() const { return {{"levels", levels}, {"orders", orders}}; }

std::vector<std::vector<int>> order_rows(OrderDesign design, int n)
{
    std::vector<int> identity(static_cast<std::size_t>(std::max(n, 0)));
    std::iota(identity.begin(), identity.end(), 0);
    if (n <= 0) {
        return {{}};
    }
    std::vector<std::vector<int>> rows;
    switch (design) {
    case OrderDesign::fixed:
    case OrderDesign::random:
        rows.push_back(identity);
        break;
    case OrderDesign::permutation: {
        auto p = identity;
        do {
            rows.push_back(p);
        } while (std::next_permutation(p.begin(), p.end()));
        break;
    }
    case OrderDesign::latin_square:
        for (int r = 0; r < n; ++r) {
            std::vector<int> row;
            for (int c = 0; c < n; ++c) {
                row.push_back((r + c) % n);
            }
            rows.push_back(row);
        }
        break;
    case OrderDesign::balanced_latin_square: {
        // Williams: the first row 0, 1, n-1, 2, n-2, ...; each further row adds
        // r mod n. For odd n the mirrored rows are added too.
        std::vector<int> first;
        for (int c = 0, lo = 1, hi = n - 1; c < n; ++c) {
            if (c == 0) {
                first.push_back(0);
            } else if (c % 2 == 1) {
                first.push_back(lo++);
            } else {
                first.push_back(hi--);
            }
        }
        for (int r = 0; r < n; ++r) {
            std::vector<int> row;
            for (const int v : first) {
                row.push_back((v + r) % n);
            }
            rows.push_back(row);
        }
        if (n % 2 == 1) {
            for (int r = 0; r < n; ++r) {
                auto row = rows[static_cast<std::size_t>(r)];
                std::reverse(row.begin(), row.end());
                rows.push_back(row);
            }
        }
        break;
    }
    }
    return rows;
}

std::vector<Cell> enumerate_cells(const Design& design)
{
    std::vector<Cell> cells{Cell{}};
    for (const auto& f : design.between) {
        std::vector<Cell> next;
        for (const auto& c : cells) {
            for (int l = 0; l < static_cast<int>(f.levels.size()); ++l) {
                Cell d = c;
                d.levels.push_back(l);
                next.push_back(std::move(d));
            }
        }
        cells = std::move(next);
    }
    for (const auto& w : design.within) {
        std::vector<Cell> next;
        const auto rows = w.counterbalanced() ? order_rows(w.order, static_cast<int>(w.items.size()))
                                              : std::vector<std::vector<int>>{{}};
        for (const auto& c : cells) {
            for (const auto& row : rows) {
                Cell d = c;
                d.orders.push_back(row);
                next.push_back(std::move(d));
            }
        }
        cells = std::move(next);
    }
    return cells;
}

std::string cell_label(const Design& design, const Cell& cell)
{
    std::string out;
    auto add = [&out](const std::string& s) {
        if (!out.empty()) {
            out += ", ";
        }
        out += s;
    };
    for (std::size_t i = 0; i < design.between.size() && i < cell.levels.size(); ++i) {
        add(design.between[i].name + "=" + design.between[i].levels[static_cast<std::size_t>(cell.levels[i])].id);
    }
    for (std::size_t i = 0; i < design.within.size() && i < cell.orders.size(); ++i) {
        if (cell.orders[i].empty()) {
            continue;
        }
        std::string order;
        for (const int k : cell.orders[i]) {
            order += (order.empty() ? "" : ">") + design.within[i].items[static_cast<std::size_t>(k)].id;
        }
        add(design.within[i].name + " order=" + order);
    }
    return out.empty() ? "(single cell)" : out;
}

} // namespace clicker::study
