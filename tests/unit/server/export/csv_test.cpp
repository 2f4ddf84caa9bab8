#include "server/export/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

using namespace clicker::exporting;

TEST(Csv, PlainFieldsAreLeftAlone)
{
    EXPECT_EQ(csv_field("abc"), "abc");
    EXPECT_EQ(csv_field(""), "");
    EXPECT_EQ(csv_field("  spaces stay  "), "  spaces stay  ");
    EXPECT_EQ(csv_field("caf\xc3\xa9"), "caf\xc3\xa9");
}

TEST(Csv, SpecialCharactersAreQuotedAndQuotesDoubled)
{
    EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
    EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csv_field("line\nbreak"), "\"line\nbreak\"");
    EXPECT_EQ(csv_field("cr\rhere"), "\"cr\rhere\"");
    EXPECT_EQ(csv_field("\""), "\"\"\"\"");
}

TEST(Csv, NumbersKeepEveryDigit)
{
    EXPECT_EQ(csv_cell(Cell{std::int64_t{-1}}), "-1");
    EXPECT_EQ(csv_cell(Cell{std::numeric_limits<std::int64_t>::min()}), "-9223372036854775808");
    EXPECT_EQ(csv_cell(Cell{0.1}), "0.1");
    EXPECT_EQ(csv_cell(Cell{0.4999999999999999}), "0.4999999999999999");
    EXPECT_EQ(csv_cell(Cell{Null{}}), "");
    // Every double reads back exactly.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 1000; ++i) {
        const double d = u(rng);
        EXPECT_EQ(std::stod(csv_cell(Cell{d})), d);
    }
}

TEST(Csv, WriterUsesCrlfAndOneHeader)
{
    std::ostringstream out;
    CsvWriter w(out);
    w.write_header({"a", "b,c"});
    w.write_row({Cell{std::int64_t{1}}, Cell{std::string("x\"y")}});
    EXPECT_EQ(out.str(), "a,\"b,c\"\r\n1,\"x\"\"y\"\r\n");
}

TEST(Csv, RoundTripOfHostileText)
{
    const std::vector<std::string> fields{"", ",", "\"", "\"\"", "a\r\nb", "\n", "=HYPERLINK(\"x\")", "tab\there",
                                          "\xe2\x9c\x94 ok", " lead", "trail ", "a,b,\"c\"\n"};
    std::ostringstream out;
    CsvWriter w(out);
    std::vector<Cell> row;
    for (const auto& f : fields) {
        row.emplace_back(f);
    }
    w.write_row(row);
    w.write_row(row);
    std::vector<std::vector<std::string>> parsed;
    ASSERT_TRUE(parse_csv(out.str(), parsed));
    ASSERT_EQ(parsed.size(), 2u);
    EXPECT_EQ(parsed[0], fields);
    EXPECT_EQ(parsed[1], fields);
}

TEST(Csv, FormulaStartsBehindSpacesAndInvisibleCharactersAreNeutralisedToo)
{
    // Fullwidth and small forms, and = + - @ after spaces, a no-break space,
    // a zero-width space, U+202E (right-to-left override) or a byte-order mark.
    for (const std::string text : {"\xEF\xBC\x9D" "1+1", "\xEF\xBC\x8B" "1", "\xEF\xBC\x8D" "1", "\xEF\xBC\xA0" "x",
                                   "\xEF\xB9\xA6" "1", " =1+1", "   +1", "\xC2\xA0" "=1", "\xE2\x80\x8B" "=1",
                                   "\xE2\x80\xAE" "=1", "\xEF\xBB\xBF" "@x", " \xE2\x80\x8B \xEF\xBC\x9D" "1"}) {
        EXPECT_TRUE(needs_apostrophe(text)) << text;
        EXPECT_EQ(csv_cell(Cell{text}).substr(0, 1), text.find_first_of(",\"") == std::string::npos ? "'" : "\"");
        EXPECT_EQ(restore_text(neutralise_text(text)), text);
    }
    // Text that merely contains them, or starts with something else after a space, is left alone.
    for (const std::string text : {"a=1", " hello", "1+1", "\xE2\x80\x8B" "a", "\xC3\xA9t\xC3\xA9", "  ", "\xFF=1"}) {
        EXPECT_FALSE(needs_apostrophe(text)) << text;
        EXPECT_EQ(csv_cell(Cell{text}), text);
    }
}

TEST(Csv, RoundTripOfRandomBytes)
{
    std::mt19937_64 rng(42);
    const std::string alphabet = "ab,\"\r\n x";
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<std::string> fields(1 + rng() % 5);
        for (auto& f : fields) {
            const auto n = rng() % 6;
            for (std::size_t i = 0; i < n; ++i) {
                f.push_back(alphabet[rng() % alphabet.size()]);
            }
        }
        // A lone empty field is an empty line, which RFC 4180 cannot tell
        // from no record; the exporter never writes a one-column table.
        if (fields.size() == 1 && fields[0].empty()) {
            continue;
        }
        std::ostringstream out;
        CsvWriter w(out);
        std::vector<Cell> row(fields.begin(), fields.end());
        w.write_row(row);
        std::vector<std::vector<std::string>> parsed;
        ASSERT_TRUE(parse_csv(out.str(), parsed));
        ASSERT_EQ(parsed.size(), 1u);
        EXPECT_EQ(parsed[0], fields);
    }
}

TEST(Csv, ParserRejectsMalformedText)
{
    std::vector<std::vector<std::string>> rows;
    EXPECT_FALSE(parse_csv("a\"b\r\n", rows));
    EXPECT_FALSE(parse_csv("\"open", rows));
    EXPECT_FALSE(parse_csv("\"closed\"x\r\n", rows));
    EXPECT_TRUE(parse_csv("a,b\r\nc,d", rows));
    EXPECT_EQ(rows.size(), 2u);
}
