#include "server/flow/participant_registry.hpp"

namespace clicker::flow {

std::string ParticipantRegistry::external_key(const std::string& source, const std::string& external_id)
{
    return source + "\n" + external_id;
}

std::shared_ptr<Participant> ParticipantRegistry::add(std::shared_ptr<Participant> p)
{
    if (const auto it = by_id_.find(p->id); it != by_id_.end()) {
        return it->second;
    }
    by_id_[p->id] = p;
    if (!p->external_id.empty()) {
        by_external_[external_key(p->source, p->external_id)] = p;
    }
    reindex(*p);
    return p;
}

void ParticipantRegistry::remove(const Participant& p)
{
    unindex(p.id);
    if (!p.external_id.empty()) {
        by_external_.erase(external_key(p.source, p.external_id));
    }
    by_id_.erase(p.id);
}

void ParticipantRegistry::unindex(const std::string& id)
{
    const auto it = indexed_.find(id);
    if (it == indexed_.end()) {
        return;
    }
    const Indexed& was = it->second;
    by_token_.erase(was.token_digest);
    active_.erase({was.last_active_us, id});
    unconsented_.erase({was.last_active_us, id});
    indexed_.erase(it);
}

void ParticipantRegistry::reindex(const Participant& p)
{
    const auto self = by_id_.find(p.id);
    if (self == by_id_.end()) {
        return;
    }
    unindex(p.id);
    indexed_[p.id] = Indexed{p.token_digest, p.status, p.last_active_us};
    if (!p.token_digest.empty()) {
        by_token_[p.token_digest] = self->second;
    }
    if (p.status == Status::active) {
        active_.insert({p.last_active_us, p.id});
    } else if (p.status == Status::started) {
        unconsented_.insert({p.last_active_us, p.id});
    }
}

std::shared_ptr<Participant> ParticipantRegistry::by_token_digest(const std::string& digest) const
{
    const auto it = by_token_.find(digest);
    return it == by_token_.end() ? nullptr : it->second;
}

std::shared_ptr<Participant> ParticipantRegistry::by_id(const std::string& id) const
{
    const auto it = by_id_.find(id);
    return it == by_id_.end() ? nullptr : it->second;
}

std::shared_ptr<Participant> ParticipantRegistry::by_external(const std::string& source,
                                                              const std::string& external_id) const
{
    const auto it = by_external_.find(external_key(source, external_id));
    return it == by_external_.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<Participant>> ParticipantRegistry::before(const TimeIndex& index,
                                                                      std::int64_t cutoff_us) const
{
    std::vector<std::shared_ptr<Participant>> out;
    for (auto it = index.begin(); it != index.end() && it->first < cutoff_us; ++it) {
        out.push_back(by_id_.at(it->second));
    }
    return out;
}

std::vector<std::shared_ptr<Participant>> ParticipantRegistry::active_before(std::int64_t cutoff_us) const
{
    return before(active_, cutoff_us);
}

std::vector<std::shared_ptr<Participant>> ParticipantRegistry::unconsented_before(std::int64_t cutoff_us) const
{
    return before(unconsented_, cutoff_us);
}

} // namespace clicker::flow
