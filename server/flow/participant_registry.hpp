#pragma once
// The participants the flow engine holds in memory, found by token digest,
// id or panel id, with two time indices so nothing scans them all: the
// consented participants still in progress by last activity (to release
// timed-out ones) and the ones that never consented (to evict the idle ones
// from memory). Not thread-safe: the flow engine holds its lock.
//
// Memory is a cache of the database: a participant that is not here (not
// loaded at start-up, or evicted) is loaded on demand (FlowEngine).

#include "server/flow/participant.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace clicker::flow {

class ParticipantRegistry {
public:
    // Adds `p` (a participant already in memory keeps its place: returns it).
    std::shared_ptr<Participant> add(std::shared_ptr<Participant> p);
    // Forgets `p` from memory (the database keeps it).
    void remove(const Participant& p);
    // Call after changing a participant's status or last activity (or its token).
    void reindex(const Participant& p);

    [[nodiscard]] std::shared_ptr<Participant> by_token_digest(const std::string& digest) const;
    [[nodiscard]] std::shared_ptr<Participant> by_id(const std::string& id) const;
    [[nodiscard]] std::shared_ptr<Participant> by_external(const std::string& source, const std::string& external_id) const;

    // Active participants last seen before `cutoff_us`, oldest first.
    [[nodiscard]] std::vector<std::shared_ptr<Participant>> active_before(std::int64_t cutoff_us) const;
    // Participants that never consented, last seen before `cutoff_us`, oldest first.
    [[nodiscard]] std::vector<std::shared_ptr<Participant>> unconsented_before(std::int64_t cutoff_us) const;

    [[nodiscard]] std::size_t size() const { return by_id_.size(); }
    [[nodiscard]] std::size_t unconsented() const { return unconsented_.size(); }

    [[nodiscard]] static std::string external_key(const std::string& source, const std::string& external_id);

private:
    struct Indexed {
        std::string token_digest;
        Status status = Status::started;
        std::int64_t last_active_us = 0;
    };
    using TimeIndex = std::set<std::pair<std::int64_t, std::string>>; // (last active, id)
    void unindex(const std::string& id);
    [[nodiscard]] std::vector<std::shared_ptr<Participant>> before(const TimeIndex& index, std::int64_t cutoff_us) const;

    std::map<std::string, std::shared_ptr<Participant>> by_id_;
    std::map<std::string, std::shared_ptr<Participant>> by_token_; // token digest
    std::map<std::string, std::shared_ptr<Participant>> by_external_;
    std::map<std::string, Indexed> indexed_; // by id: what the indices hold now
    TimeIndex active_;
    TimeIndex unconsented_;
};

} // namespace clicker::flow
