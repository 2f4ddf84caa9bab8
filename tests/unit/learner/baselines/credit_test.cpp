#include "learner/baselines/credit.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner::baselines;

// Uniform delay on [0.2, 0.8] s, density 1/0.6; values worked by hand.
TEST(TamerCredit, IntegralsOfTheUniformDelay)
{
    const UniformDelay d{0.2, 0.8};
    // Event [0, 1], press at 1.0: delays [0, 1] cover all of [0.2, 0.8].
    EXPECT_DOUBLE_EQ(credit(d, 0.0, 1.0, 1.0), 1.0);
    // Press at 0.5: delays [-0.5, 0.5] meet [0.2, 0.8] on [0.2, 0.5].
    EXPECT_DOUBLE_EQ(credit(d, 0.0, 1.0, 0.5), 0.3 / 0.6);
    // Press at 1.5: delays [0.5, 1.5] meet it on [0.5, 0.8].
    EXPECT_DOUBLE_EQ(credit(d, 0.0, 1.0, 1.5), 0.3 / 0.6);
    // Short event [1, 1.2], press at 1.6: delays [0.4, 0.6] lie inside.
    EXPECT_DOUBLE_EQ(credit(d, 1.0, 1.2, 1.6), 0.2 / 0.6);
    // Too early (press 0.1 s after the start) and too late (0.8 s after the end).
    EXPECT_EQ(credit(d, 0.0, 1.0, 0.1), 0.0);
    EXPECT_EQ(credit(d, 0.0, 1.0, 1.8), 0.0);
    EXPECT_EQ(credit(d, 0.0, 1.0, -3.0), 0.0);
}

TEST(TamerCredit, BackToBackEventsShareOnePress)
{
    const UniformDelay d{0.2, 0.8};
    // Events [0,1] and [1,2]; a press at 1.5 is split 0.5 / 0.5.
    EXPECT_NEAR(credit(d, 0.0, 1.0, 1.5) + credit(d, 1.0, 2.0, 1.5), 1.0, 1e-12);
    // Any press far from the edges sums to 1 over a tiling of events.
    double total = 0.0;
    for (int k = 0; k < 10; ++k)
        total += credit(d, 0.25 * k, 0.25 * (k + 1), 1.7);
    EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(TamerCredit, Validation)
{
    EXPECT_THROW(validate(UniformDelay{0.8, 0.2}), std::invalid_argument);
    EXPECT_THROW(validate(UniformDelay{-0.1, 0.2}), std::invalid_argument);
    EXPECT_NO_THROW(validate(UniformDelay{0.0, 0.8}));
    EXPECT_THROW((void)credit(UniformDelay{}, 1.0, 0.5, 2.0), std::invalid_argument);
}
