#pragma once
// An exported CSV file read back with parse_csv_fields, cells by column name.

#include "support/read_text.hpp"

#include "server/export/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace clicker::testing {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<exporting::ParsedField>> rows; // without the header

    static CsvTable parse(const std::string& text)
    {
        CsvTable t;
        std::vector<std::vector<exporting::ParsedField>> all;
        EXPECT_TRUE(exporting::parse_csv_fields(text, all));
        if (all.empty()) {
            ADD_FAILURE() << "no header";
            return t;
        }
        for (const auto& f : all[0]) {
            t.header.push_back(f.text);
        }
        t.rows.assign(all.begin() + 1, all.end());
        for (const auto& r : t.rows) {
            EXPECT_EQ(r.size(), t.header.size());
        }
        return t;
    }
    static CsvTable read(const std::filesystem::path& p) { return parse(read_text(p)); }

    [[nodiscard]] std::size_t column(const std::string& name) const
    {
        for (std::size_t i = 0; i < header.size(); ++i) {
            if (header[i] == name) {
                return i;
            }
        }
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
    // The text of a cell; "<NULL>" for an unquoted empty field (SQL NULL).
    [[nodiscard]] std::string at(std::size_t row, const std::string& name) const
    {
        const auto& f = rows.at(row).at(column(name));
        return f.text.empty() && !f.quoted ? std::string("<NULL>") : f.text;
    }
};

} // namespace clicker::testing
