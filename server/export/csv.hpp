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

// OWASP CSV injection: a text cell that begins with = + - @ tab CR or LF
// would be read as a formula by a spreadsheet, and so would one where such
// a character (or its fullwidth form, e.g. U+FF1D) follows leading spaces or
// invisible characters (zero-width space, U+202E and the other bidi
// controls). Such text gets one leading apostrophe (a spreadsheet then shows
// it as text); so that the rule can be undone without ambiguity, text that
// itself begins with an apostrophe gets one too. Reading back: strip one
// leading apostrophe from a text cell (parse_csv does). Numbers are never
// touched: they are not text cells.
[[nodiscard]] bool needs_apostrophe(std::string_view text);
[[nodiscard]] std::string neutralise_text(std::string_view text);
// The inverse of neutralise_text.
[[nodiscard]] std::string restore_text(std::string_view field);

// The text of a cell: integers in decimal, reals in the shortest form that
// reads back to the same double, NULL as an empty field, text neutralised
// and quoted; an empty text is written as "" so it differs from NULL.
[[nodiscard]] std::string csv_cell(const Cell& cell);

// Appends csv_cell(cell) to `out` without temporaries (the export's hot path).
void append_cell(std::string& out, const Cell& cell);

// Each record is built in one reused buffer and handed to the stream with a
// single write, so a million rows cost a million writes into the stream's
// own buffer, not tens of millions of small insertions.
class CsvWriter {
public:
    explicit CsvWriter(std::ostream& out) : out_(out) {}
    void write_header(const std::vector<std::string>& names);
    void write_row(const std::vector<Cell>& cells);

private:
    std::ostream& out_;
    std::string record_;
};

// Parses CSV text back into rows of fields (for round-trip tests and tools),
// undoing neutralise_text on every field. Returns false on malformed input
// (a quote inside an unquoted field, an unterminated quoted field).
[[nodiscard]] bool parse_csv(std::string_view text, std::vector<std::vector<std::string>>& rows);

// One parsed field with whether it was quoted: an unquoted empty field is
// NULL, a quoted empty field ("") is the empty text.
struct ParsedField {
    std::string text; // restore_text already applied
    bool quoted = false;
};
[[nodiscard]] bool parse_csv_fields(std::string_view text, std::vector<std::vector<ParsedField>>& rows);

} // namespace clicker::exporting
