#pragma once
// RFC 4180 CSV: fields separated by commas, records by CRLF; a field that
// holds a comma, a double quote, CR or LF is quoted, with inner quotes
// doubled. Written by hand (CSV quoting is small) and tested hard in
// tests/unit/server/csv_test.cpp.

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace clicker::exporting {

struct Null {};
using Cell = std::variant<Null, std::int64_t, double, std::string>;

// The text of one field, quoted when RFC 4180 requires it.
[[nodiscard]] std::string csv_field(std::string_view text);

// The text of a cell: integers in decimal, reals in the shortest form that
// reads back to the same double, NULL as an empty field.
[[nodiscard]] std::string csv_cell(const Cell& cell);

class CsvWriter {
public:
    explicit CsvWriter(std::ostream& out) : out_(out) {}
    void write_header(const std::vector<std::string>& names);
    void write_row(const std::vector<Cell>& cells);

private:
    std::ostream& out_;
};

// Parses CSV text back into rows of fields (for round-trip tests and tools).
// Returns false on malformed input (a quote inside an unquoted field, an
// unterminated quoted field).
[[nodiscard]] bool parse_csv(std::string_view text, std::vector<std::vector<std::string>>& rows);

} // namespace clicker::exporting
