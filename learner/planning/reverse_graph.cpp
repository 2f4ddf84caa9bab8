#include "learner/planning/reverse_graph.hpp"

#include "learner/cleanup/cleanup_world.hpp"

#include <stdexcept>
#include <string>

namespace clicker::learner::planning {

namespace {
constexpr ActionId planning_actions = cleanup::id(cleanup::Action::noop); // N, S, E, W, pull
}

ReverseGraph::ReverseGraph(const cleanup::StateSpace& space) : offsets_(space.size() + 1, 0)
{
    // Counting pass, prefix sums, then a filling pass: two scans, no per-state vectors.
    for (StateId s = 0; s < space.size(); ++s) {
        for (ActionId a = 0; a < planning_actions; ++a) {
            const StateId t = space.next(s, a);
            if (t != cleanup::StateSpace::none && t != s) {
                ++offsets_[t + 1];
            }
        }
    }
    for (std::size_t i = 1; i < offsets_.size(); ++i) {
        offsets_[i] += offsets_[i - 1];
    }
    sources_.resize(offsets_.back());
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (StateId s = 0; s < space.size(); ++s) {
        for (ActionId a = 0; a < planning_actions; ++a) {
            const StateId t = space.next(s, a);
            if (t != cleanup::StateSpace::none && t != s) {
                sources_[fill[t]++] = static_cast<std::uint32_t>(s);
            }
        }
    }
}

std::span<const std::uint32_t> ReverseGraph::predecessors(StateId target) const
{
    if (target >= num_states()) {
        throw std::invalid_argument("reverse graph: state " + std::to_string(target) + " out of range");
    }
    return std::span<const std::uint32_t>(sources_).subspan(offsets_[target], offsets_[target + 1] - offsets_[target]);
}

std::size_t ReverseGraph::memory_bytes() const noexcept
{
    return (offsets_.capacity() + sources_.capacity()) * sizeof(std::uint32_t);
}

} // namespace clicker::learner::planning
