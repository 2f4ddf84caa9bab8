#include "server/practice/feedback_practice.hpp"

#include "learner/sokoban/scoring.hpp"

#include <stdexcept>

namespace clicker::practice {

namespace sokoban = learner::sokoban;

namespace {

std::vector<sokoban::PracticeStep> sequence_for(const sokoban::World& world, std::size_t length, std::uint64_t seed)
{
    learner::Rng rng(seed);
    return sokoban::practice_sequence(world, rng, length);
}

} // namespace

FeedbackPractice::FeedbackPractice(std::shared_ptr<const sokoban::World> world, PracticeMethod method,
                                   int required_streak, std::size_t sequence_length, std::uint64_t seed)
    : world_(std::move(world)),
      method_(method),
      required_streak_(required_streak),
      sequence_(sequence_for(*world_, sequence_length, seed))
{
    if (sequence_.empty()) {
        throw std::invalid_argument("feedback practice: the sequence is empty");
    }
}

PracticeItem FeedbackPractice::current() const
{
    const std::size_t n = sequence_.size();
    return {answered_ % n, answered_ / n, sequence_[answered_ % n]};
}

AnswerOutcome FeedbackPractice::answer(const PracticeAnswer& a)
{
    const PracticeItem item = current();
    bool correct = false;
    if (method_ == PracticeMethod::sfra) {
        if (a.feedback == learner::Feedback::none || a.suggestion) {
            throw std::invalid_argument("feedback practice: SfRA takes a reward or a punishment");
        }
        correct = sokoban::feedback_correct(*world_, item.step.state, item.step.action, a.feedback);
    } else {
        if (!a.suggestion || *a.suggestion >= 4 || a.feedback != learner::Feedback::none) {
            throw std::invalid_argument("feedback practice: SfAA takes one of the four moves");
        }
        correct = sokoban::suggestion_correct(*world_, item.step.state, *a.suggestion);
    }
    ++answered_;
    if (correct) {
        ++correct_;
        ++streak_;
    } else {
        streak_ = 0;
    }
    return {item, correct, streak_};
}

const char* move_result(const learner::sokoban::World& world, const learner::sokoban::PracticeStep& step)
{
    if (step.next_state == step.state) {
        return "blocked";
    }
    const auto before = world.box(step.state);
    const auto after = world.box(step.next_state);
    return before.x != after.x || before.y != after.y ? "pushed" : "moved";
}

} // namespace clicker::practice
