#pragma once
// A port of BURLAP's HashIndexedHeap (burlap.datastructures, 2015): an
// array-backed binary max-heap with a hash index from key to heap slot. Its
// exact sift rules decide which of several equal-priority nodes the 2015 A*
// expands first, so they are reproduced operation for operation: insert
// appends and sifts up past strictly smaller parents only; poll moves the
// last element to the root and heapifies down (left child first, a child
// replaces its parent only when strictly larger); a priority change runs the
// down-heapify first and sifts up only if nothing moved down.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace clicker::learner::burlap2015 {

template <class Key, class Hash = std::hash<Key>>
class HashIndexedHeap {
public:
    struct Entry {
        Key key;
        double priority = 0.0;
        std::size_t payload = 0; // what the caller stores with the key (a node index)
    };

    [[nodiscard]] std::size_t size() const noexcept { return nodes_.size(); }
    [[nodiscard]] bool empty() const noexcept { return nodes_.empty(); }

    // The stored entry with an equal key, if any.
    [[nodiscard]] const Entry* find(const Key& key) const
    {
        const auto it = index_.find(key);
        return it == index_.end() ? nullptr : &nodes_[it->second];
    }

    // Throws std::invalid_argument if an equal key is already stored (BURLAP's
    // callers never do that; allowing it would corrupt the index).
    void insert(Entry e)
    {
        if (index_.count(e.key) > 0) {
            throw std::invalid_argument("HashIndexedHeap: key already stored");
        }
        const std::size_t i = nodes_.size();
        index_[e.key] = i;
        nodes_.push_back(std::move(e));
        refresh(i);
    }

    // Removes and returns the root (the largest priority). Throws
    // std::out_of_range when empty.
    Entry poll()
    {
        if (nodes_.empty()) {
            throw std::out_of_range("HashIndexedHeap: poll on an empty heap");
        }
        Entry top = nodes_.front();
        index_.erase(top.key);
        if (nodes_.size() != 1) {
            set(0, nodes_.back());
            nodes_.pop_back();
            heapify_down(0);
        } else {
            nodes_.pop_back();
        }
        return top;
    }

    // Changes the priority and payload of the stored entry with this key and
    // restores the heap order (BURLAP's setAuxInfoTo + refreshPriority).
    // Does nothing if the key is not stored.
    void update(const Key& key, double priority, std::size_t payload)
    {
        const auto it = index_.find(key);
        if (it == index_.end()) {
            return;
        }
        const std::size_t i = it->second;
        nodes_[i].priority = priority;
        nodes_[i].payload = payload;
        refresh(i);
    }

private:
    void refresh(std::size_t i)
    {
        if (heapify_down(i)) {
            return;
        }
        while (i > 0) {
            const std::size_t p = (i + 1) / 2 - 1;
            if (!(nodes_[p].priority < nodes_[i].priority)) {
                break;
            }
            swap_slots(p, i);
            i = p;
        }
    }

    // Returns true if the element moved.
    bool heapify_down(std::size_t i)
    {
        bool moved = false;
        for (;;) {
            const std::size_t l = 2 * (i + 1) - 1;
            const std::size_t r = 2 * (i + 1);
            std::size_t largest = i;
            if (l < nodes_.size() && nodes_[l].priority > nodes_[i].priority) {
                largest = l;
            }
            if (r < nodes_.size() && nodes_[r].priority > nodes_[largest].priority) {
                largest = r;
            }
            if (largest == i) {
                return moved;
            }
            swap_slots(i, largest);
            i = largest;
            moved = true;
        }
    }

    void swap_slots(std::size_t a, std::size_t b)
    {
        std::swap(nodes_[a], nodes_[b]);
        index_[nodes_[a].key] = a;
        index_[nodes_[b].key] = b;
    }

    void set(std::size_t i, Entry e)
    {
        index_[e.key] = i;
        nodes_[i] = std::move(e);
    }

    std::vector<Entry> nodes_;
    std::unordered_map<Key, std::size_t, Hash> index_;
};

} // namespace clicker::learner::burlap2015
