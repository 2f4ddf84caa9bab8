#include "server/session/feedback_window.hpp"

namespace clicker::session {

void FeedbackWindow::open(std::int64_t step)
{
    step_ = step;
    presses_.clear();
}

void FeedbackWindow::add(const Press& press) { presses_.push_back(press); }

learner::Feedback FeedbackWindow::credited() const
{
    if (presses_.empty()) {
        return learner::Feedback::none;
    }
    // Presses are added in the order the server received them: the last one
    // received is the participant's final word on this action.
    return presses_.back().value > 0 ? learner::Feedback::reward : learner::Feedback::punish;
}

} // namespace clicker::session
