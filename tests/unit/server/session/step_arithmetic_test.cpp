// Attribution within one window and the deadline arithmetic, without a session.
#include "server/session/feedback_window.hpp"
#include "server/session/step_clock.hpp"

#include <gtest/gtest.h>

namespace {

using namespace clicker::session;
using clicker::learner::Feedback;
using std::chrono::milliseconds;

Press press(std::int64_t seq, int value) { return Press{seq, 0, value, clicker::protocol::InputDevice::key, 0.0, seq}; }

TEST(FeedbackWindow, NoPressGivesNoFeedback)
{
    FeedbackWindow w;
    w.open(4);
    EXPECT_EQ(w.credited(), Feedback::none);
    EXPECT_EQ(w.step(), 4);
}

TEST(FeedbackWindow, TheLastPressSetsTheValueAndAllAreKept)
{
    FeedbackWindow w;
    w.open(0);
    w.add(press(0, 1));
    w.add(press(1, 1));
    w.add(press(2, -1));
    EXPECT_EQ(w.credited(), Feedback::punish);
    EXPECT_EQ(w.presses().size(), 3U);
}

TEST(FeedbackWindow, ANewWindowStartsAtZero)
{
    FeedbackWindow w;
    w.open(0);
    w.add(press(0, 1));
    w.open(1);
    EXPECT_EQ(w.credited(), Feedback::none);
    EXPECT_TRUE(w.presses().empty());
}

TEST(StepClock, DeadlinesAreAbsolute)
{
    StepClock c;
    const SteadyTime t0{std::chrono::seconds(100)};
    c.start(t0, milliseconds(500));
    EXPECT_EQ(c.deadline(), t0 + milliseconds(500));
    // However late the handler ran, the next step is due at the deadline.
    c.start(c.deadline(), milliseconds(1250));
    EXPECT_EQ(c.deadline(), t0 + milliseconds(1750));
}

TEST(StepClock, APauseKeepsTheTimeLeft)
{
    StepClock c;
    const SteadyTime t0{std::chrono::seconds(100)};
    c.start(t0, milliseconds(1000));
    c.pause(t0 + milliseconds(300));
    c.pause(t0 + milliseconds(400)); // already paused: no effect
    c.resume(t0 + milliseconds(10300));
    EXPECT_EQ(c.deadline(), t0 + milliseconds(11000));
    EXPECT_EQ(c.paused_for(), milliseconds(10000));
    c.pause(t0 + milliseconds(12000)); // after the deadline: nothing left
    c.resume(t0 + milliseconds(13000));
    EXPECT_EQ(c.deadline(), t0 + milliseconds(13000));
}

TEST(StepClock, IntervalsRoundToTheMicrosecond)
{
    EXPECT_EQ(interval_duration(0.5), std::chrono::microseconds(500000));
    EXPECT_EQ(interval_duration(1.2345675), std::chrono::microseconds(1234568));
}

} // namespace
