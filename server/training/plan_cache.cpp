#include "server/training/plan_cache.hpp"

#include <boost/asio/post.hpp>

namespace clicker::training {

namespace {

// Every field of the layout, so different layouts never share plans.
std::string layout_key(const learner::cleanup::Layout& l)
{
    std::string k = std::to_string(l.width) + 'x' + std::to_string(l.height);
    const auto rect = [&k](const learner::cleanup::Rect& r) {
        k += ' ' + std::to_string(r.left) + ',' + std::to_string(r.right) + ',' + std::to_string(r.bottom) + ',' +
             std::to_string(r.top);
    };
    for (const auto& r : l.rooms) {
        k += "|room " + r.name + ' ' + r.color;
        rect(r.bounds);
    }
    for (const auto& d : l.doors) {
        k += "|door " + d.name;
        rect(d.bounds);
    }
    for (const auto& b : l.blocks) {
        k += "|block " + b.name + ' ' + b.color + ' ' + b.shape + ' ' + std::to_string(b.x) + ',' + std::to_string(b.y);
    }
    k += "|agent " + l.agent.name + ' ' + std::to_string(l.agent.x) + ',' + std::to_string(l.agent.y) + ',' +
         std::to_string(static_cast<int>(l.agent.direction));
    return k;
}

} // namespace

PlanCache::PlanCache(std::size_t threads) : pool_(threads) {}

std::shared_ptr<learner::burlap2015::PlanMemo> PlanCache::burlap_memo(const learner::cleanup::Environment& environment)
{
    const std::string key = layout_key(environment.layout);
    const std::lock_guard lock(mutex_);
    auto& memo = memos_[key];
    if (!memo) {
        memo = std::make_shared<learner::burlap2015::PlanMemo>();
    }
    return memo;
}

PlanCache::~PlanCache() { pool_.join(); }

void PlanCache::get(const learner::cleanup::Environment& environment, const std::vector<std::string>& tasks,
                    PlansReady done)
{
    std::string key = layout_key(environment.layout);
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
