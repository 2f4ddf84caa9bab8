#include "server/simulate/control_player.hpp"

#include <deque>
#include <random>
#include <vector>

namespace clicker::simulate {

namespace ls = learner::sokoban;

namespace {

constexpr learner::ActionId num_moves = 4;

template <class Container>
learner::ActionId pick(const Container& options, learner::Rng& rng)
{
    return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
}

} // namespace

std::optional<learner::ActionId> move_to_win(const ls::World& world, learner::StateId s, learner::Rng& rng)
{
    if (world.is_terminal(s)) {
        return std::nullopt;
    }
    return pick(world.optimal_actions(s), rng);
}

std::optional<learner::ActionId> move_to_lose(const ls::World& world, learner::StateId s, learner::Rng& rng)
{
    if (world.is_terminal(s)) {
        return std::nullopt;
    }
    // Breadth-first from s, remembering the first move of the path to each
    // state; the first deadlock found is a nearest one. Won states end a
    // game with a win, so they are not walked through.
    std::vector<int> first(world.num_states(), -1);
    std::deque<learner::StateId> queue;
    std::vector<learner::ActionId> firsts_to_loss;
    std::vector<int> depth(world.num_states(), -1);
    depth[s] = 0;
    for (learner::ActionId m = 0; m < num_moves; ++m) {
        const learner::StateId n = world.move(s, m);
        if (n == s) {
            continue; // blocked
        }
        if (world.status(n) == ls::Status::loss) {
            firsts_to_loss.push_back(m); // every deadlock one move away is as near as any
            continue;
        }
        if (depth[n] < 0 && world.status(n) == ls::Status::live) {
            depth[n] = 1;
            first[n] = static_cast<int>(m);
            queue.push_back(n);
        }
    }
    if (!firsts_to_loss.empty()) {
        return pick(firsts_to_loss, rng);
    }
    while (!queue.empty()) {
        const learner::StateId c = queue.front();
        queue.pop_front();
        for (learner::ActionId m = 0; m < num_moves; ++m) {
            const learner::StateId n = world.move(c, m);
            if (depth[n] >= 0) {
                continue;
            }
            if (world.status(n) == ls::Status::loss) {
                return static_cast<learner::ActionId>(first[c]);
            }
            if (world.status(n) == ls::Status::live) {
                depth[n] = depth[c] + 1;
                first[n] = first[c];
                queue.push_back(n);
            }
        }
    }
    return std::nullopt;
}

} // namespace clicker::simulate
