#include "learner/burlap2015/hash_indexed_heap.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using clicker::learner::burlap2015::HashIndexedHeap;

namespace {

std::vector<std::string> drain(HashIndexedHeap<std::string>& heap)
{
    std::vector<std::string> order;
    while (!heap.empty()) {
        order.push_back(heap.poll().key);
    }
    return order;
}

} // namespace

TEST(Burlap2015Heap, LargestPriorityFirst)
{
    HashIndexedHeap<std::string> heap;
    heap.insert({"a", -5.0, 0});
    heap.insert({"b", -1.0, 1});
    heap.insert({"c", -3.0, 2});
    EXPECT_EQ(drain(heap), (std::vector<std::string>{"b", "c", "a"}));
}

// Equal priorities are not served first-in-first-out: after the root leaves,
// the LAST element moves to the root and stays there, because a child
// replaces its parent only when strictly larger. [a, b, c] all at -3 polls
// as a, c, b.
TEST(Burlap2015Heap, TiesFollowTheArrayNotTheInsertionOrder)
{
    HashIndexedHeap<std::string> heap;
    heap.insert({"a", -3.0, 0});
    heap.insert({"b", -3.0, 1});
    heap.insert({"c", -3.0, 2});
    EXPECT_EQ(drain(heap), (std::vector<std::string>{"a", "c", "b"}));
}

// Insert sifts up past strictly smaller parents only. Array after the
// inserts: [n -6, s -8, e -8] then w -6 lands at slot 3, passes s (slot 1)
// but not n: [n, w, e, s]. Polling n moves s to the root, w (left child,
// -6) beats it, e (-8) does not beat w: [w, s, e]; polling w leaves [e, s]
// (s is not strictly larger than e).
TEST(Burlap2015Heap, TheOrderOfTheFourMoveSuccessors)
{
    HashIndexedHeap<std::string> heap;
    heap.insert({"n", -6.0, 0});
    heap.insert({"s", -8.0, 1});
    heap.insert({"e", -8.0, 2});
    heap.insert({"w", -6.0, 3});
    EXPECT_EQ(drain(heap), (std::vector<std::string>{"n", "w", "e", "s"}));
}

TEST(Burlap2015Heap, UpdateRaisesAndKeepsTheIndex)
{
    HashIndexedHeap<std::string> heap;
    heap.insert({"a", -1.0, 0});
    heap.insert({"b", -4.0, 1});
    heap.insert({"c", -5.0, 2});
    heap.update("c", 0.0, 7);
    ASSERT_NE(heap.find("c"), nullptr);
    EXPECT_EQ(heap.find("c")->payload, 7U);
    EXPECT_EQ(heap.find("zz"), nullptr);
    const auto top = heap.poll();
    EXPECT_EQ(top.key, "c");
    EXPECT_EQ(heap.find("c"), nullptr);
    EXPECT_EQ(drain(heap), (std::vector<std::string>{"a", "b"}));
}

TEST(Burlap2015Heap, RejectsDuplicatesAndEmptyPolls)
{
    HashIndexedHeap<std::string> heap;
    heap.insert({"a", 0.0, 0});
    EXPECT_THROW(heap.insert({"a", 1.0, 1}), std::invalid_argument);
    (void)heap.poll();
    EXPECT_THROW((void)heap.poll(), std::out_of_range);
}
