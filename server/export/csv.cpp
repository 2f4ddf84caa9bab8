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

namespace {

// The code point at `at` of UTF-8 text and its length in bytes; 0xFFFD and
// one byte for a malformed sequence (which is then no formula character).
std::pair<char32_t, std::size_t> code_point_at(std::string_view text, std::size_t at)
{
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char b0 = byte(at);
    if (b0 < 0x80) {
        return {b0, 1};
    }
    const std::size_t length = b0 >= 0xF0 ? 4 : b0 >= 0xE0 ? 3 : b0 >= 0xC0 ? 2 : 0;
    if (length == 0 || at + length > text.size()) {
        return {0xFFFD, 1};
    }
    char32_t cp = b0 & (0x7F >> length);
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(at + i) & 0xC0) != 0x80) {
            return {0xFFFD, 1};
        }
        cp = (cp << 6) | (byte(at + i) & 0x3F);
    }
    return {cp, length};
}

// Characters a spreadsheet skips or that hide what follows: spaces, and
// the invisible format characters (zero-width space, joiners, the bidi
// overrides such as U+202E, the byte-order mark).
bool invisible_or_space(char32_t c)
{
    return c == ' ' || c == 0xA0 || c == 0x3000 || (c >= 0x200B && c <= 0x200F) || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2060 && c <= 0x2064) || (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF;
}

// = + - @ and their fullwidth and small forms, which some spreadsheets
// also read as the start of a formula.
bool formula_start(char32_t c)
{
    return c == '=' || c == '+' || c == '-' || c == '@' || c == 0xFF1D || c == 0xFF0B || c == 0xFF0D || c == 0xFF20 ||
           c == 0xFE66 || c == 0xFE62 || c == 0xFE63 || c == 0xFE6B;
}

} // namespace

bool needs_apostrophe(std::string_view text)
{
    if (text.empty()) {
        return false;
    }
    const char first = text.front();
    if (first == '\t' || first == '\r' || first == '\n' || first == '\'') {
        return true;
    }
    // The common case, one comparison: plain text that starts with a letter or digit.
    if (static_cast<unsigned char>(first) < 0x80 && first != ' ' && !formula_start(static_cast<unsigned char>(first))) {
        return false;
    }
    // A formula character after any run of spaces and invisible characters.
    for (std::size_t at = 0; at < text.size();) {
        const auto [cp, length] = code_point_at(text, at);
        if (formula_start(cp)) {
            return true;
        }
        if (!invisible_or_space(cp)) {
            return false;
        }
        at += length;
    }
    return false;
}

std::string neutralise_text(std::string_view text)
{
    if (needs_apostrophe(text)) {
        return "'" + std::string(text);
    }
    return std::string(text);
}

std::string restore_text(std::string_view field)
{
    if (!field.empty() && field.front() == '\'') {
        field.remove_prefix(1);
    }
    return std::string(field);
}

namespace {

// The characters that force quoting, as a table: one lookup per byte (the
// export's hottest loop; find_first_of would call memchr per byte).
constexpr std::array<bool, 256> quote_table()
{
    std::array<bool, 256> t{};
    t[static_cast<unsigned char>(',')] = t[static_cast<unsigned char>('"')] = true;
    t[static_cast<unsigned char>('\r')] = t[static_cast<unsigned char>('\n')] = true;
    return t;
}
constexpr std::array<bool, 256> needs_quote = quote_table();

} // namespace

void append_cell(std::string& out, const Cell& cell)
{
    if (std::holds_alternative<Null>(cell)) {
        return;
    }
    std::array<char, 32> buffer{};
    if (const auto* i = std::get_if<std::int64_t>(&cell)) {
        const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *i);
        out.append(buffer.data(), result.ptr);
        return;
    }
    if (const auto* d = std::get_if<double>(&cell)) {
        // to_chars without a precision gives the shortest text that parses
        // back to exactly this double.
        const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), *d);
        out.append(buffer.data(), result.ptr);
        return;
    }
    const std::string& text = std::get<std::string>(cell);
    if (text.empty()) {
        out += "\"\"";
        return;
    }
    const bool apostrophe = needs_apostrophe(text);
    bool quote = false;
    for (const char c : text) {
        if (needs_quote[static_cast<unsigned char>(c)]) {
            quote = true;
            break;
        }
    }
    if (!quote) {
        if (apostrophe) {
            out.push_back('\'');
        }
        out += text;
        return;
    }
    out.push_back('"');
    if (apostrophe) {
        out.push_back('\'');
    }
    for (const char c : text) {
        if (c == '"') {
            out.push_back('"');
        }
        out.push_back(c);
    }
    out.push_back('"');
}

std::string csv_cell(const Cell& cell)
{
    std::string out;
    append_cell(out, cell);
    return out;
}

void CsvWriter::write_header(const std::vector<std::string>& names)
{
    record_.clear();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i) {
            record_.push_back(',');
        }
        record_ += csv_field(names[i]);
    }
    record_ += "\r\n";
    out_.write(record_.data(), static_cast<std::streamsize>(record_.size()));
}

void CsvWriter::write_row(const std::vector<Cell>& cells)
{
    record_.clear();
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) {
            record_.push_back(',');
        }
        append_cell(record_, cells[i]);
    }
    record_ += "\r\n";
    out_.write(record_.data(), static_cast<std::streamsize>(record_.size()));
}

bool parse_csv_fields(std::string_view text, std::vector<std::vector<ParsedField>>& rows)
{
    rows.clear();
    std::vector<ParsedField> row;
    std::string field;
    bool quoted = false;      // inside a quoted field
    bool was_quoted = false;  // the current field began with a quote
    bool field_started = false;
    const auto end_field = [&] {
        row.push_back(ParsedField{restore_text(field), was_quoted});
        field.clear();
        was_quoted = field_started = false;
    };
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
            end_field();
        } else if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
                ++i;
            }
            end_field();
            rows.push_back(std::move(row));
            row.clear();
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
        end_field();
        rows.push_back(std::move(row));
    }
    return true;
}

bool parse_csv(std::string_view text, std::vector<std::vector<std::string>>& rows)
{
    std::vector<std::vector<ParsedField>> parsed;
    rows.clear();
    if (!parse_csv_fields(text, parsed)) {
        return false;
    }
    rows.reserve(parsed.size());
    for (auto& r : parsed) {
        std::vector<std::string> out;
        out.reserve(r.size());
        for (auto& f : r) {
            out.push_back(std::move(f.text));
        }
        rows.push_back(std::move(out));
    }
    return true;
}

} // namespace clicker::exporting
