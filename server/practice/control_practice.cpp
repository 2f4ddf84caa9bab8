#include "server/practice/control_practice.hpp"

#include <stdexcept>

namespace clicker::practice {

namespace sokoban = learner::sokoban;

std::string_view result_name(MoveResult r)
{
    switch (r) {
    case MoveResult::moved: return "moved";
    case MoveResult::blocked: return "blocked";
    case MoveResult::win: return "win";
    case MoveResult::loss: return "loss";
    }
    return "moved";
}

ControlPractice::ControlPractice(std::shared_ptr<const sokoban::World> world, int wins_needed, int losses_needed,
                                 std::uint64_t seed)
    : world_(std::move(world)), wins_needed_(wins_needed), losses_needed_(losses_needed), rng_(seed)
{
    state_ = fresh_start();
}

// A start that is already won or lost would end before the first move, so
// it is drawn again (as practice_sequence does).
learner::StateId ControlPractice::fresh_start()
{
    learner::StateId s = world_->sample_start(rng_);
    while (world_->is_terminal(s)) {
        s = world_->sample_start(rng_);
    }
    return s;
}

MoveOutcome ControlPractice::move(learner::ActionId m)
{
    if (m >= 4) {
        throw std::invalid_argument("control practice: not a move");
    }
    MoveOutcome out;
    out.before = state_;
    out.action = m;
    out.after = world_->move(state_, m);
    out.episode = episode_;
    ++moves_;
    switch (world_->status(out.after)) {
    case sokoban::Status::win:
        out.result = MoveResult::win;
        ++wins_;
        break;
    case sokoban::Status::loss:
        out.result = MoveResult::loss;
        ++losses_;
        break;
    case sokoban::Status::live:
        out.result = out.after == out.before ? MoveResult::blocked : MoveResult::moved;
        break;
    }
    if (out.result == MoveResult::win || out.result == MoveResult::loss) {
        ++episode_;
        state_ = fresh_start();
    } else {
        state_ = out.after;
    }
    return out;
}

} // namespace clicker::practice
