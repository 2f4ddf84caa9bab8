#pragma once
// One copy of each distinct resolved phase definition, shared by every
// participant whose flow has it. Participants of one cell and order resolve
// to equal params (the seeds are kept beside them, not in them), and a
// flow's params are most of what the flow engine holds per participant
// (about 94 KB in need-for-speed, its blocks' layouts): without sharing, a
// study's memory grew with its participants, not with its design.

#include "server/study/flow_resolver.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace clicker::study {

class ParamsPool {
public:
    // Points each phase's params at the pooled equal definition (pooling it
    // if it is the first). Safe from any thread.
    void share(std::vector<ResolvedPhase>& phases);
    // Distinct definitions some flow still holds.
    [[nodiscard]] std::size_t size();

private:
    void forget_unused(); // drops entries no participant holds any more

    std::mutex mutex_;
    // By the hash of the definition's text; equal hashes are compared whole.
    std::unordered_multimap<std::size_t, std::weak_ptr<const nlohmann::json>> by_hash_;
    std::size_t forget_at_ = 256;
};

} // namespace clicker::study
