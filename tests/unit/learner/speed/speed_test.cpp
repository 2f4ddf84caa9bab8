#include "learner/speed/entropy.hpp"
#include "learner/speed/speed_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace clicker::learner::speed {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> xs)
{
    Eigen::VectorXd v(static_cast<Eigen::Index>(xs.size()));
    Eigen::Index i = 0;
    for (double x : xs) {
        v(i++) = x;
    }
    return v;
}

TEST(NormalisedEntropy, HandMadeDistributions)
{
    EXPECT_NEAR(normalised_entropy(vec({0.25, 0.25, 0.25, 0.25}), 4), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(normalised_entropy(vec({0.0, 1.0, 0.0, 0.0}), 4), 0.0);
    // Two equally likely of four applicable: log 2 / log 4.
    EXPECT_NEAR(normalised_entropy(vec({0.5, 0.0, 0.5, 0.0}), 4), 0.5, 1e-15);
    // (1/2 ln 2 + 2 * 1/4 ln 4) / ln 3 = 1.5 ln 2 / ln 3.
    EXPECT_NEAR(normalised_entropy(vec({0.5, 0.25, 0.25}), 3), 0.946394630357186, 1e-15);
    // The base is |A(s)|, not the vector length: six slots, five applicable.
    EXPECT_NEAR(normalised_entropy(vec({0.2, 0.2, 0.2, 0.2, 0.2, 0.0}), 5), 1.0, 1e-15);
    EXPECT_NEAR(normalised_entropy(vec({0.2, 0.2, 0.2, 0.2, 0.2, 0.0}), 6), std::log(5.0) / std::log(6.0), 1e-15);
    // One applicable action: no uncertainty.
    EXPECT_DOUBLE_EQ(normalised_entropy(vec({0.5, 0.5}), 1), 0.0);
    EXPECT_DOUBLE_EQ(normalised_entropy(vec({1.0}), 0), 0.0);
    EXPECT_THROW((void)normalised_entropy(vec({-0.1, 1.1}), 2), std::invalid_argument);
    EXPECT_THROW((void)normalised_entropy(vec({std::numeric_limits<double>::quiet_NaN(), 1.0}), 2),
                 std::invalid_argument);
}

SpeedModel model(SpeedKind k)
{
    SpeedModel m;
    m.kind = k;
    return m;
}

TEST(SpeedModel, FixedIgnoresEntropy)
{
    const SpeedModel m = model(SpeedKind::fixed);
    for (double h : {0.0, 0.1, 0.5, 1.0}) {
        EXPECT_DOUBLE_EQ(m.interval_seconds(h), 1.2);
    }
    SpeedModel fast = m;
    fast.fixed_interval = 0.8;
    EXPECT_DOUBLE_EQ(fast.interval_seconds(0.7), 0.8);
}

TEST(SpeedModel, LinearFromThetaFastToThetaSlow)
{
    const SpeedModel m = model(SpeedKind::linear);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.0), 0.5);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.1), 0.65);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.5), 1.25);
    EXPECT_DOUBLE_EQ(m.interval_seconds(1.0), 2.0);
}

TEST(SpeedModel, SigmoidCentredAtHalf)
{
    // 0.5 + 1.5 / (1 + exp(-10 (h - 0.5))): exp(5) at h = 0, exp(4) at 0.1.
    const SpeedModel m = model(SpeedKind::sigmoid);
    EXPECT_NEAR(m.interval_seconds(0.0), 0.5100392763864273, 1e-15);
    EXPECT_NEAR(m.interval_seconds(0.1), 0.5269793149431373, 1e-15);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.5), 1.25);
    EXPECT_NEAR(m.interval_seconds(1.0), 1.9899607236135728, 1e-15);
    SpeedModel steep = m;
    steep.sigmoid_centre = 0.2;
    EXPECT_DOUBLE_EQ(steep.interval_seconds(0.2), 1.25);
}

TEST(SpeedModel, ThresholdIsStrict)
{
    const SpeedModel m = model(SpeedKind::threshold);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.0), 0.5);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.1), 0.5); // not above 0.1
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.1000001), 2.0);
    EXPECT_DOUBLE_EQ(m.interval_seconds(0.5), 2.0);
    EXPECT_DOUBLE_EQ(m.interval_seconds(1.0), 2.0);
}

TEST(SpeedModel, Validation)
{
    SpeedModel m = model(SpeedKind::linear);
    EXPECT_NO_THROW(m.validate());
    EXPECT_THROW((void)m.interval_seconds(1.5), std::invalid_argument);
    EXPECT_THROW((void)m.interval_seconds(-0.1), std::invalid_argument);
    EXPECT_THROW((void)m.interval_seconds(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    SpeedModel bad = m;
    bad.theta_fast = 3.0; // slower than theta_slow
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = m;
    bad.theta_fast = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = m;
    bad.sigmoid_slope = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = m;
    bad.sigmoid_centre = 0.5 * 1000; // a centre in milliseconds, the misreading of Eq. 4
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = m;
    bad.threshold = -0.1;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = m;
    bad.fixed_interval = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    EXPECT_EQ(speed_kind_name(SpeedKind::sigmoid), "sigmoid");
}

} // namespace
} // namespace clicker::learner::speed
