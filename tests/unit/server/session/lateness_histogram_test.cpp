// The step-lateness histogram's fine buckets: every sample from 10 us to 10 s
// lands in a bucket whose upper bound is at most 6.25% above it (issue 17:
// at most 10%), and p50 ... p99.9 are read from them within that bound.
#include "server/session/lateness_histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>

using clicker::session::LatenessHistogram;

TEST(LatenessHistogram, EverySampleFrom10usTo10sIsWithinSixAndAQuarterPercentOfItsBound)
{
    int checked = 0;
    for (double v = 10; v <= 10e6; v *= 1.013) {
        for (const auto sample : {static_cast<std::int64_t>(v), static_cast<std::int64_t>(v) + 1}) {
            const std::int64_t upper = LatenessHistogram::fine_upper_us(LatenessHistogram::fine_index(sample));
            ASSERT_GE(upper, sample);
            ASSERT_LE(static_cast<double>(upper), static_cast<double>(sample) * 1.0625) << sample;
            ++checked;
        }
    }
    EXPECT_GT(checked, 2000);
    for (std::int64_t small = 0; small < 16; ++small) {
        EXPECT_EQ(LatenessHistogram::fine_upper_us(LatenessHistogram::fine_index(small)), small);
    }
}

TEST(LatenessHistogram, FineBucketsAreContiguousAndEndInOneOpenBucket)
{
    for (std::size_t i = 0; i < LatenessHistogram::fine_buckets; ++i) {
        const std::int64_t upper = LatenessHistogram::fine_upper_us(i);
        ASSERT_EQ(LatenessHistogram::fine_index(upper), i);
        ASSERT_EQ(LatenessHistogram::fine_index(upper + 1), i + 1) << "a gap or an overlap after " << upper;
    }
    EXPECT_EQ(LatenessHistogram::fine_index(40'000'000), LatenessHistogram::fine_buckets); // 40 s: open
    EXPECT_EQ(LatenessHistogram::fine_index(-5), 0U);
}

TEST(LatenessHistogram, QuantilesComeFromTheFineBucketsNotTheCoarseOnes)
{
    LatenessHistogram h;
    // 10,000 samples 1 us ... 10 ms: the q-quantile is q * 10 ms.
    for (std::int64_t i = 1; i <= 10000; ++i) {
        h.add(i);
    }
    const auto j = h.to_json();
    EXPECT_EQ(j["count"], 10000);
    EXPECT_EQ(j["max_us"], 10000);
    for (const auto& [key, truth] : {std::pair{"p50_us", 5000.0}, {"p90_us", 9000.0}, {"p99_us", 9900.0},
                                    {"p999_us", 9990.0}}) {
        const double got = j[key].get<double>();
        EXPECT_GE(got, truth) << key;
        EXPECT_LE(got, std::min(truth * 1.0625, 10000.0)) << key;
    }
    std::int64_t in_fine = j["fine"]["open"].get<std::int64_t>();
    for (const auto& pair : j["fine"]["counts"]) {
        in_fine += pair[1].get<std::int64_t>();
    }
    EXPECT_EQ(in_fine, 10000);
    // The coarse buckets say only that p99 is in (5 ms, 10 ms].
    EXPECT_EQ(j["buckets"][6]["le_us"], 10000);
}

TEST(LatenessHistogram, ASampleBeyondTheLastBucketIsReadAsTheMaximum)
{
    LatenessHistogram h;
    for (int i = 0; i < 99; ++i) {
        h.add(200);
    }
    h.add(45'000'000); // 45 s: the open bucket
    const auto j = h.to_json();
    EXPECT_EQ(j["fine"]["open"], 1);
    EXPECT_EQ(j["p999_us"], 45'000'000);
    EXPECT_LE(j["p99_us"].get<std::int64_t>(), 212);
    EXPECT_GE(j["p99_us"].get<std::int64_t>(), 200);
}

TEST(LatenessHistogram, AnEmptyHistogramReadsZero)
{
    const auto j = LatenessHistogram().to_json();
    EXPECT_EQ(j["p50_us"], 0);
    EXPECT_EQ(j["p999_us"], 0);
    EXPECT_TRUE(j["fine"]["counts"].empty());
}
