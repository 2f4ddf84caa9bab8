#pragma once
// The exact planner's precompute (state space + one planner per task) for
// each (environment, task list), computed once and shared read-only by every
// session. Building it can take most of a second for the largest 2015
// environment, so it runs on this cache's own thread pool, never on an I/O
// thread; callers get the result through a callback on a pool thread and
// hop back to their own strand. Entries are keyed by the whole layout, not
// the command: two environments may share a command.

#include "learner/burlap2015/plan_memo.hpp"
#include "learner/cleanup/layout_json.hpp"
#include "learner/planning/environment_plans.hpp"

#include <boost/asio/thread_pool.hpp>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace clicker::training {

using PlansReady = std::function<void(std::shared_ptr<const learner::planning::EnvironmentPlans> plans, std::string error)>;

class PlanCache {
public:
    explicit PlanCache(std::size_t threads = 1);
    ~PlanCache();
    PlanCache(const PlanCache&) = delete;
    PlanCache& operator=(const PlanCache&) = delete;

    // Calls done once the plans for these tasks exist (at once, on the
    // caller's thread, if they already do; otherwise on a pool thread).
    void get(const learner::cleanup::Environment& environment, const std::vector<std::string>& tasks,
             PlansReady done);

    // The 2015 planner's memo for this environment's layout, shared by every
    // burlap-2015 session of it (learner/burlap2015/plan_memo.hpp).
    [[nodiscard]] std::shared_ptr<learner::burlap2015::PlanMemo> burlap_memo(const learner::cleanup::Environment& environment);

    [[nodiscard]] std::size_t size() const;

private:
    struct Entry {
        std::shared_ptr<const learner::planning::EnvironmentPlans> plans;
        std::string error;
        bool ready = false;
        std::vector<PlansReady> waiting;
    };

    mutable std::mutex mutex_;
    std::map<std::string, Entry> entries_; // by layout and task list
    std::map<std::string, std::shared_ptr<learner::burlap2015::PlanMemo>> memos_; // by layout
    boost::asio::thread_pool pool_;
};

} // namespace clicker::training
