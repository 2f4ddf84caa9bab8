#include "learner/cleanup/state_space.hpp"

#include <bit>
#include <stdexcept>
#include <string>

namespace clicker::learner::cleanup {

namespace {

// splitmix64's finaliser: packed keys differ in few low bits, so they need mixing.
std::uint64_t mix(std::uint64_t x) noexcept
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ULL;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebULL;
    x ^= x >> 31;
    return x;
}

} // namespace

StateSpace::StateSpace(CleanupWorld world) : world_(std::move(world))
{
    build(world_.start());
}

StateSpace::StateSpace(CleanupWorld world, const Positions& start) : world_(std::move(world))
{
    build(start);
}

void StateSpace::build(const Positions& start)
{
    const Layout& layout = world_.layout();
    const auto cells = static_cast<std::uint64_t>(layout.width) * static_cast<std::uint64_t>(layout.height);
    bits_per_cell_ = static_cast<unsigned>(std::bit_width(cells - 1));
    if (bits_per_cell_ == 0) {
        bits_per_cell_ = 1;
    }
    const std::size_t objects = 1 + world_.num_blocks();
    if (objects * bits_per_cell_ > 64) {
        throw std::invalid_argument("cleanup state space: " + std::to_string(objects) + " objects on " +
                                    std::to_string(cells) + " cells do not pack into 64 bits");
    }
    if (!world_.applicable(start, id(Action::north))) { // validates the block count
        throw std::invalid_argument("cleanup state space: bad start positions");
    }
    for (std::size_t b = 0; b < start.block_x.size(); ++b) {
        if (!world_.in_grid(start.block_x[b], start.block_y[b])) {
            throw std::invalid_argument("cleanup state space: start block outside the grid");
        }
    }
    if (!world_.in_grid(start.agent_x, start.agent_y)) {
        throw std::invalid_argument("cleanup state space: start agent outside the grid");
    }

    index_.assign(1024, no_id);
    insert(pack(start.agent_x, start.agent_y, start.block_x, start.block_y));

    std::vector<int> bx(world_.num_blocks());
    std::vector<int> by(world_.num_blocks());
    std::vector<int> nbx(world_.num_blocks());
    std::vector<int> nby(world_.num_blocks());
    // keys_ doubles as the BFS queue: ids are handed out in discovery order.
    for (std::size_t s = 0; s < keys_.size(); ++s) {
        int ax = 0;
        int ay = 0;
        unpack(keys_[s], ax, ay, bx, by);
        for (ActionId a = 0; a < stored_actions; ++a) {
            int nax = ax;
            int nay = ay;
            nbx = bx;
            nby = by;
            Direction facing = Direction::south;
            std::uint32_t succ = no_id;
            if (world_.step(nax, nay, nbx, nby, a, facing)) {
                succ = insert(pack(nax, nay, nbx, nby));
            }
            successors_.push_back(succ);
        }
    }
    keys_.shrink_to_fit();
    successors_.shrink_to_fit();
}

std::uint64_t StateSpace::pack(int ax, int ay, const std::vector<int>& bx, const std::vector<int>& by) const
{
    const auto w = static_cast<std::uint64_t>(world_.layout().width);
    std::uint64_t key = static_cast<std::uint64_t>(ay) * w + static_cast<std::uint64_t>(ax);
    for (std::size_t b = 0; b < bx.size(); ++b) {
        const std::uint64_t c = static_cast<std::uint64_t>(by[b]) * w + static_cast<std::uint64_t>(bx[b]);
        key |= c << (bits_per_cell_ * (b + 1));
    }
    return key;
}

void StateSpace::unpack(std::uint64_t key, int& ax, int& ay, std::vector<int>& bx, std::vector<int>& by) const
{
    const auto w = static_cast<std::uint64_t>(world_.layout().width);
    const std::uint64_t mask = (std::uint64_t{1} << bits_per_cell_) - 1;
    const std::uint64_t c0 = key & mask;
    ax = static_cast<int>(c0 % w);
    ay = static_cast<int>(c0 / w);
    bx.resize(world_.num_blocks());
    by.resize(world_.num_blocks());
    for (std::size_t b = 0; b < bx.size(); ++b) {
        const std::uint64_t c = (key >> (bits_per_cell_ * (b + 1))) & mask;
        bx[b] = static_cast<int>(c % w);
        by[b] = static_cast<int>(c / w);
    }
}

std::uint32_t StateSpace::lookup(std::uint64_t key) const noexcept
{
    const std::size_t mask = index_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
        const std::uint32_t id = index_[i];
        if (id == no_id || keys_[id] == key) {
            return id;
        }
    }
}

std::uint32_t StateSpace::insert(std::uint64_t key)
{
    const std::size_t mask = index_.size() - 1;
    std::size_t i = mix(key) & mask;
    for (;; i = (i + 1) & mask) {
        const std::uint32_t id = index_[i];
        if (id == no_id) {
            break;
        }
        if (keys_[id] == key) {
            return id;
        }
    }
    if (keys_.size() >= no_id - 1) {
        throw std::invalid_argument("cleanup state space: more than 2^32 - 2 states");
    }
    const auto id = static_cast<std::uint32_t>(keys_.size());
    keys_.push_back(key);
    index_[i] = id;
    if (2 * keys_.size() > index_.size()) {
        grow_index();
    }
    return id;
}

void StateSpace::grow_index()
{
    std::vector<std::uint32_t> bigger(index_.size() * 2, no_id);
    const std::size_t mask = bigger.size() - 1;
    for (std::uint32_t id = 0; id < keys_.size(); ++id) {
        std::size_t i = mix(keys_[id]) & mask;
        while (bigger[i] != no_id) {
            i = (i + 1) & mask;
        }
        bigger[i] = id;
    }
    index_.swap(bigger);
}

void StateSpace::check_state(StateId s) const
{
    if (s >= keys_.size()) {
        throw std::invalid_argument("cleanup state id " + std::to_string(s) + " out of range (" +
                                    std::to_string(keys_.size()) + " states)");
    }
}

std::optional<StateId> StateSpace::find(const Positions& p) const
{
    if (p.block_x.size() != world_.num_blocks() || p.block_y.size() != world_.num_blocks()) {
        return std::nullopt;
    }
    if (!world_.in_grid(p.agent_x, p.agent_y)) {
        return std::nullopt;
    }
    for (std::size_t b = 0; b < p.block_x.size(); ++b) {
        if (!world_.in_grid(p.block_x[b], p.block_y[b])) {
            return std::nullopt;
        }
    }
    const std::uint32_t id = lookup(pack(p.agent_x, p.agent_y, p.block_x, p.block_y));
    if (id == no_id) {
        return std::nullopt;
    }
    return StateId{id};
}

Positions StateSpace::positions(StateId s) const
{
    Positions p;
    positions_into(s, p);
    return p;
}

void StateSpace::positions_into(StateId s, Positions& out) const
{
    check_state(s);
    unpack(keys_[s], out.agent_x, out.agent_y, out.block_x, out.block_y);
    out.direction = Direction::south;
}

StateId StateSpace::next(StateId s, ActionId a) const
{
    check_state(s);
    if (a < stored_actions) {
        const std::uint32_t succ = successors_[s * stored_actions + a];
        return succ == no_id ? none : StateId{succ};
    }
    if (a == id(Action::noop)) {
        return world_.options().noop_enabled ? s : none;
    }
    throw std::invalid_argument("cleanup action id " + std::to_string(a) + " out of range");
}

std::uint8_t StateSpace::applicable_mask(StateId s) const
{
    check_state(s);
    std::uint8_t mask = 0;
    for (ActionId a = 0; a < num_actions; ++a) {
        if (next(s, a) != none) {
            mask = static_cast<std::uint8_t>(mask | (1U << a));
        }
    }
    return mask;
}

std::size_t StateSpace::num_applicable(StateId s) const
{
    return static_cast<std::size_t>(std::popcount(applicable_mask(s)));
}

std::vector<ActionId> StateSpace::applicable_actions(StateId s) const
{
    std::vector<ActionId> out;
    for (ActionId a = 0; a < num_actions; ++a) {
        if (next(s, a) != none) {
            out.push_back(a);
        }
    }
    return out;
}

std::size_t StateSpace::memory_bytes() const noexcept
{
    return keys_.capacity() * sizeof(std::uint64_t) + successors_.capacity() * sizeof(std::uint32_t) +
           index_.capacity() * sizeof(std::uint32_t);
}

} // namespace clicker::learner::cleanup
