#include "learner/replay/java_double.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

using clicker::learner::replay::java_double_to_string;
using clicker::learner::replay::parse_java_double;

// Spellings Java 8's Double.toString gives for these values.
TEST(ReplayJavaDouble, PlainNotationBetweenOneThousandthAndTenMillion)
{
    EXPECT_EQ(java_double_to_string(0.32), "0.32");
    EXPECT_EQ(java_double_to_string(0.4999999999999999), "0.4999999999999999");
    EXPECT_EQ(java_double_to_string(1.0), "1.0");
    EXPECT_EQ(java_double_to_string(-1.0), "-1.0");
    EXPECT_EQ(java_double_to_string(0.001), "0.001");
    EXPECT_EQ(java_double_to_string(100.0), "100.0");
    EXPECT_EQ(java_double_to_string(123.456), "123.456");
    EXPECT_EQ(java_double_to_string(9999999.0), "9999999.0");
    EXPECT_EQ(java_double_to_string(0.1 + 0.2), "0.30000000000000004");
}

TEST(ReplayJavaDouble, ScientificNotationOutsideThatRange)
{
    EXPECT_EQ(java_double_to_string(2.5e-5), "2.5E-5");
    EXPECT_EQ(java_double_to_string(1e-4), "1.0E-4");
    EXPECT_EQ(java_double_to_string(9.99e-4), "9.99E-4");
    EXPECT_EQ(java_double_to_string(1e7), "1.0E7");
    EXPECT_EQ(java_double_to_string(1.2345e10), "1.2345E10");
    EXPECT_EQ(java_double_to_string(-3.0e-300), "-3.0E-300");
}

TEST(ReplayJavaDouble, SpecialValues)
{
    EXPECT_EQ(java_double_to_string(0.0), "0.0");
    EXPECT_EQ(java_double_to_string(-0.0), "-0.0");
    EXPECT_EQ(java_double_to_string(std::numeric_limits<double>::infinity()), "Infinity");
    EXPECT_EQ(java_double_to_string(-std::numeric_limits<double>::infinity()), "-Infinity");
    EXPECT_EQ(java_double_to_string(std::numeric_limits<double>::quiet_NaN()), "NaN");
    EXPECT_TRUE(std::isnan(parse_java_double("NaN")));
    EXPECT_EQ(parse_java_double("-Infinity"), -std::numeric_limits<double>::infinity());
}

TEST(ReplayJavaDouble, ParsesJavaSpellingsExactly)
{
    EXPECT_EQ(parse_java_double("2.5E-5"), 2.5e-5);
    EXPECT_EQ(parse_java_double("0.4999999999999999"), 0.4999999999999999);
    EXPECT_EQ(parse_java_double("-1.0"), -1.0);
    EXPECT_THROW((void)parse_java_double(""), std::invalid_argument);
    EXPECT_THROW((void)parse_java_double("0.5x"), std::invalid_argument);
    EXPECT_THROW((void)parse_java_double("abc"), std::invalid_argument);
}

// Every number the 2015 Java code wrote into the fixture logs (beliefs,
// rewards, feedback presses) must come back as the same text.
TEST(ReplayJavaDouble, RoundTripsEveryNumberOfTheFixtureLogs)
{
    namespace fs = std::filesystem;
    const fs::path root = fs::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions";
    ASSERT_TRUE(fs::is_directory(root));
    std::size_t checked = 0;
    std::size_t scientific = 0;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".tbeliefs" && ext != ".sbeliefs" && ext != ".feedback") {
            continue;
        }
        std::ifstream in(entry.path());
        std::string line;
        while (std::getline(in, line)) {
            if (line == "##" || line.empty()) {
                continue;
            }
            std::istringstream words(line);
            std::string word;
            while (words >> word) {
                EXPECT_EQ(java_double_to_string(parse_java_double(word)), word) << entry.path();
                ++checked;
                scientific += word.find('E') != std::string::npos ? 1 : 0;
                if (ext != ".feedback") {
                    break; // the rest of a belief line is the hypothesis name
                }
            }
        }
    }
    EXPECT_GT(checked, 1000U);
    EXPECT_GT(scientific, 0U); // the fixture exercises the E notation too
}
