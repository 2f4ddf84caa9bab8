#pragma once
// Feedback practice (Raza et al., section 7.3): "a sequence of 50
// state-action pairs, where the actions were chosen randomly. This sequence
// was repeated in a cycle if required", until "seven consecutive correct
// feedbacks". Each answer is scored by the paper's oracle
// (learner/sokoban/scoring.hpp) against the item's state:
//   SfRA  reward on an optimal action or punish on any other is correct
//   SfAA  a suggested action is correct iff it is optimal in the state
// Pure and deterministic for a seed.

#include "learner/core/types.hpp"
#include "learner/sokoban/practice.hpp"
#include "learner/sokoban/world.hpp"
#include "server/practice/practice_block.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace clicker::practice {

struct PracticeItem {
    std::size_t position = 0; // in the sequence, 0..length-1
    std::size_t cycle = 0;    // how many times the sequence was shown in full before
    learner::sokoban::PracticeStep step;
};

// What the participant gave: `feedback` for SfRA, `suggestion` for SfAA.
struct PracticeAnswer {
    learner::Feedback feedback = learner::Feedback::none;
    std::optional<learner::ActionId> suggestion;
};

struct AnswerOutcome {
    PracticeItem item; // the item answered
    bool correct = false;
    int streak = 0;    // consecutive correct answers, this one included
};

// What the item's move did, for the page's words: "blocked" (a wall, or the
// box against a wall: nothing moved), "pushed" (the box moved) or "moved".
[[nodiscard]] const char* move_result(const learner::sokoban::World& world, const learner::sokoban::PracticeStep& step);

class FeedbackPractice {
public:
    FeedbackPractice(std::shared_ptr<const learner::sokoban::World> world, PracticeMethod method, int required_streak,
                     std::size_t sequence_length, std::uint64_t seed);

    [[nodiscard]] PracticeItem current() const;

    // Throws std::invalid_argument for an answer of the wrong mode (SfRA
    // without reward/punish, SfAA without one of the four moves).
    AnswerOutcome answer(const PracticeAnswer& a);

    [[nodiscard]] bool passed() const { return streak_ >= required_streak_; }
    [[nodiscard]] int streak() const { return streak_; }
    [[nodiscard]] int required_streak() const { return required_streak_; }
    [[nodiscard]] std::size_t answered() const { return answered_; }
    [[nodiscard]] std::size_t correct_answers() const { return correct_; }
    [[nodiscard]] PracticeMethod method() const { return method_; }
    [[nodiscard]] const std::vector<learner::sokoban::PracticeStep>& sequence() const { return sequence_; }
    [[nodiscard]] const learner::sokoban::World& world() const { return *world_; }

private:
    std::shared_ptr<const learner::sokoban::World> world_;
    PracticeMethod method_;
    int required_streak_;
    std::vector<learner::sokoban::PracticeStep> sequence_;
    std::size_t answered_ = 0;
    std::size_t correct_ = 0;
    int streak_ = 0;
};

} // namespace clicker::practice
