#include "server/export/csv.hpp"

#include <array>
#include <charconv>

namespace clicker::exporting {

std::string csv_field(std::string_view text)
{
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
        return std::string(text);
    }
    std::string quoted;
    quoted.reserve(text.size() + 2);
    quoted.push_back('"');
    for (char c : text) {
        if (c == '"') {
            quoted.push_back('"');
        }
        quoted.push_back(c);
    }
    quoted.push_back('"');
    return quoted;
}

std::string csv_cell(const Cell& cell)
{
    if (std::holds_alternative<Null>(cell)) {
        return {};
    }
    if (const auto* i = std::get_if<std::int64_t>(&cell)) {
        return std::to_string(*i);
    }
    if (const auto* d = std::get_if<double>(&cell)) {
        // to_chars without a precision gives the shortest text that parses
        // back to exactly this double.
        std::array<char, 32> buffer{};
        const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *d);
        return std::string(buffer.data(), result.ptr);
    }
    return csv_field(std::get<std::string>(cell));
}

void CsvWriter::write_header(const std::vector<std::string>& names)
{
    for (std::size_t i = 0; i < names.size(); ++i) {
        out_ << (i ? "," : "") << csv_field(names[i]);
    }
    out_ << "\r\n";
}

void CsvWriter::write_row(const std::vector<Cell>& cells)
{
    for (std::size_t i = 0; i < cells.size(); ++i) {
        out_ << (i ? "," : "") << csv_cell(cells[i]);
    }
    out_ << "\r\n";
}

bool parse_csv(std::string_view text, std::vector<std::vector<std::string>>& rows)
{
    rows.clear();
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;      // inside a quoted field
    bool was_quoted = false;  // the current field began with a quote
    bool field_started = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"') {
                if (i + 1 < text.size() && text[i + 1] == '"') {
                    field.push_back('"');
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                field.push_back(c);
            }
            continue;
        }
        if (c == '"') {
            if (field_started) {
                return false; // a quote inside an unquoted (or closed) field
            }
            quoted = was_quoted = field_started = true;
        } else if (c == ',') {
            row.push_back(std::move(field));
            field.clear();
            was_quoted = field_started = false;
        } else if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
                ++i;
            }
            row.push_back(std::move(field));
            rows.push_back(std::move(row));
            row.clear();
            field.clear();
            was_quoted = field_started = false;
        } else {
            if (was_quoted) {
                return false; // text after a closing quote
            }
            field.push_back(c);
            field_started = true;
        }
    }
    if (quoted) {
        return false;
    }
    if (field_started || !row.empty()) {
        row.push_back(std::move(field));
        rows.push_back(std::move(row));
    }
    return true;
}

} // namespace clicker::exporting
