#include "learner/burlap2015/plan_memo.hpp"

namespace clicker::learner::burlap2015 {

PlanKey PlanMemo::key_of(const Subgoal& task, const cleanup::Positions& start)
{
    PlanKey k = plan_key(start);
    k.coords.insert(k.coords.begin(), {static_cast<int>(task.kind), static_cast<int>(task.region),
                                       static_cast<int>(task.block), static_cast<int>(start.direction)});
    return k;
}

std::shared_ptr<const PlanEntries> PlanMemo::find(const Subgoal& task, const cleanup::Positions& start) const
{
    const PlanKey k = key_of(task, start);
    const std::lock_guard lock(mutex_);
    const auto it = entries_.find(k);
    return it == entries_.end() ? nullptr : it->second;
}

std::shared_ptr<const PlanEntries> PlanMemo::insert(const Subgoal& task, const cleanup::Positions& start,
                                                    PlanEntries entries)
{
    auto value = std::make_shared<const PlanEntries>(std::move(entries));
    const PlanKey k = key_of(task, start);
    const std::lock_guard lock(mutex_);
    return entries_.try_emplace(k, std::move(value)).first->second;
}

std::size_t PlanMemo::size() const
{
    const std::lock_guard lock(mutex_);
    return entries_.size();
}

} // namespace clicker::learner::burlap2015
