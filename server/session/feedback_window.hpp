#pragma once
// Attribution of presses to the agent's actions (LAMBDAS,
// DynamicFeedbackEnvironment): every press that arrives while an action's
// feedback window is open belongs to that action; the last one sets the
// value the learner sees, and every press is kept for the record. There is
// no credit to earlier actions, and the signal starts at 0 in each window.

#include "learner/core/types.hpp"
#include "server/protocol/client_message.hpp"

#include <cstdint>
#include <vector>

namespace clicker::session {

struct Press {
    std::int64_t seq = 0;
    std::int64_t shown_step = -1; // the step on screen when the participant pressed
    int value = 0;                // +1 or -1
    protocol::InputDevice input = protocol::InputDevice::button;
    double client_time_ms = 0.0;
    std::int64_t received_us = 0;
};

class FeedbackWindow {
public:
    // Opens the window of `step`, dropping the previous window's presses.
    void open(std::int64_t step);
    // Records a press received while the window is open.
    void add(const Press& press);
    // The value the learner is given for this window's action.
    [[nodiscard]] learner::Feedback credited() const;
    [[nodiscard]] std::int64_t step() const { return step_; }
    [[nodiscard]] const std::vector<Press>& presses() const { return presses_; }

private:
    std::int64_t step_ = -1;
    std::vector<Press> presses_;
};

} // namespace clicker::session
