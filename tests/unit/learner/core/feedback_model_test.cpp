#include "learner/core/feedback_model.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace clicker::learner;

namespace {
const FeedbackStrategy balanced{"balanced", 0.75, 0.75, 0.1};
const FeedbackStrategy rplus_pminus{"R+/P-", 0.75, 0.85, 0.1};
} // namespace

// Values worked by hand from the table in learner-algorithms.md 1.1.
TEST(FeedbackModel, RightActionTable)
{
    EXPECT_DOUBLE_EQ(feedback_likelihood(balanced, Feedback::reward, true), 0.9 * 0.25);
    EXPECT_DOUBLE_EQ(feedback_likelihood(balanced, Feedback::punish, true), 0.1 * 0.25);
    EXPECT_DOUBLE_EQ(feedback_likelihood(balanced, Feedback::none, true), 0.9 * 0.75 + 0.1 * 0.75);
}

TEST(FeedbackModel, WrongActionTable)
{
    EXPECT_DOUBLE_EQ(feedback_likelihood(rplus_pminus, Feedback::reward, false), 0.1 * 0.25);
    EXPECT_DOUBLE_EQ(feedback_likelihood(rplus_pminus, Feedback::punish, false), 0.9 * 0.15);
    EXPECT_DOUBLE_EQ(feedback_likelihood(rplus_pminus, Feedback::none, false), 0.1 * 0.75 + 0.9 * 0.85);
}

TEST(FeedbackModel, EachJudgementSumsToOne)
{
    for (bool right : {true, false}) {
        const double total = feedback_likelihood(rplus_pminus, Feedback::reward, right) +
                             feedback_likelihood(rplus_pminus, Feedback::punish, right) +
                             feedback_likelihood(rplus_pminus, Feedback::none, right);
        EXPECT_NEAR(total, 1.0, 1e-15);
    }
}

TEST(FeedbackModel, RejectsParametersOutsideUnitInterval)
{
    EXPECT_THROW(validate(FeedbackStrategy{"bad", 1.2, 0.5, 0.1}), std::invalid_argument);
    EXPECT_THROW(validate(FeedbackStrategy{"bad", 0.5, 0.5, -0.1}), std::invalid_argument);
    EXPECT_NO_THROW(validate(balanced));
}
