#include "server/training/plan_cache.hpp"

#include <boost/asio/post.hpp>

namespace clicker::training {

PlanCache::PlanCache(std::size_t threads) : pool_(threads) {}

PlanCache::~PlanCache() { pool_.join(); }

void PlanCache::get(const learner::cleanup::Environment& environment, const std::vector<std::string>& tasks,
                    PlansReady done)
{
    std::string key = environment.command;
    for (const auto& t : tasks) {
        key += '\n' + t;
    }
    std::unique_lock lock(mutex_);
    auto [it, inserted] = entries_.try_emplace(key);
    Entry& entry = it->second;
    if (entry.ready) {
        auto plans = entry.plans;
        auto error = entry.error;
        lock.unlock();
        done(std::move(plans), std::move(error));
        return;
    }
    entry.waiting.push_back(std::move(done));
    if (!inserted) {
        return; // someone already asked; the computation is under way
    }
    boost::asio::post(pool_, [this, key, layout = environment.layout, tasks] {
        std::shared_ptr<const learner::planning::EnvironmentPlans> plans;
        std::string error;
        try {
            plans = std::make_shared<const learner::planning::EnvironmentPlans>(layout, tasks);
        } catch (const std::exception& e) {
            error = e.what();
        }
        std::vector<PlansReady> waiting;
        {
            const std::lock_guard guard(mutex_);
            Entry& e = entries_.at(key);
            e.plans = plans;
            e.error = error;
            e.ready = true;
            waiting.swap(e.waiting);
        }
        for (auto& w : waiting) {
            w(plans, error);
        }
    });
}

std::size_t PlanCache::size() const
{
    const std::lock_guard lock(mutex_);
    return entries_.size();
}

} // namespace clicker::training
