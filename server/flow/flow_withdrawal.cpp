// FlowEngine's withdrawal and unlinking (flow_engine.hpp). Both run their
// SQL as writer jobs, so they are ordered with every other write: whatever
// the participant's page had queued before the withdrawal is stored, and
// then deleted with the rest.
#include "server/flow/flow_engine.hpp"

#include "server/storage/writer.hpp"

#include <spdlog/spdlog.h>

namespace clicker::flow {

using nlohmann::json;

void FlowEngine::withdraw(withdrawal::WithdrawalRequest request, std::string withdrawn_by, EndLiveTraining end_live,
                          ReplyFn reply)
{
    if (request.target.study.empty()) {
        request.target.study = study_.name;
    }
    auto found = std::make_shared<std::optional<withdrawal::Found>>();
    auto problem = std::make_shared<std::string>();
    storage::WriteJob find;
    find.apply = [found, problem, target = request.target](SQLite::Database& db) {
        *found = withdrawal::find_participant(db, target, *problem);
    };
    find.done = [this, found, problem, request = std::move(request), by = std::move(withdrawn_by),
                 end_live = std::move(end_live), reply](bool ok, const std::string& error) mutable {
        if (!ok) {
            spdlog::warn("withdrawal: the participant could not be looked up: {}", error);
            return reply({503, {{"error", "the database could not be read; nothing was deleted; try again"}}, ""});
        }
        if (!*found) {
            return reply({404, {{"error", *problem}}, ""});
        }
        const std::string id = (*found)->participant_id;
        std::shared_ptr<Participant> held;
        {
            std::lock_guard lock(mutex_);
            withdrawn_.insert(id);
            if (auto p = registry_.by_id(id)) {
                count_in_fill(*p, -1);
                p->withdrawn = true;
                registry_.remove(*p);
                held = std::move(p);
            }
        }
        // The live session stops (and stops writing) before the delete is queued.
        end_live(id, [this, found, held, request = std::move(request), by = std::move(by), reply] {
            auto deleted = std::make_shared<std::size_t>(0);
            auto erased = std::make_shared<std::optional<withdrawal::Found>>();
            storage::WriteJob erase;
            erase.apply = [deleted, erased, who = **found, reason = request.reason, by, now = clock_()](SQLite::Database& db) {
                // Read again: the status may have changed since the lookup.
                std::string missing;
                withdrawal::Target again;
                again.participant_id = who.participant_id;
                *erased = withdrawal::find_participant(db, again, missing);
                if (*erased) {
                    *deleted = withdrawal::erase_participant(db, **erased, reason, by, now);
                }
            };
            erase.done = [this, found, held, deleted, erased, reply](bool stored, const std::string& why) {
                std::unique_lock lock(mutex_);
                const withdrawal::Found& who = **found;
                if (!stored) {
                    // Nothing was deleted: the participant may come back as they were.
                    withdrawn_.erase(who.participant_id);
                    if (held) {
                        held->withdrawn = false;
                        count_in_fill(*held, +1);
                        registry_.add(held);
                    }
                    lock.unlock();
                    spdlog::error("withdrawal of participant {} failed: {}", who.participant_id, why);
                    return reply({503, {{"error", "the delete failed (" + why + "); nothing was deleted; try again"}}, ""});
                }
                if (!held && *erased && (*erased)->study == study_.name) {
                    const auto status = parse_status((*erased)->status);
                    Participant gone;
                    gone.cell = (*erased)->cell;
                    gone.status = status.value_or(Status::started);
                    count_in_fill(gone, -1);
                }
                lock.unlock();
                spdlog::info("participant {} withdrawn from {}: {} rows deleted", who.participant_id, who.study, *deleted);
                reply({200, {{"withdrawn", who.participant_id}, {"study", who.study}, {"rows_deleted", *deleted}}, ""});
            };
            const auto refused = erase.done;
            if (!writer_.submit(std::move(erase))) {
                refused(false, "the write queue is full");
            }
        });
    };
    if (!writer_.submit(std::move(find))) {
        reply({503, {{"error", "the server is too busy to look the participant up; try again"}}, ""});
    }
}

void FlowEngine::unlink_ids(withdrawal::UnlinkRequest request, ReplyFn reply)
{
    auto report = std::make_shared<withdrawal::UnlinkReport>();
    storage::WriteJob job;
    job.apply = [report, request, now = clock_()](SQLite::Database& db) {
        *report = withdrawal::unlink_panel_ids(db, request, now);
    };
    job.done = [this, report, reply](bool ok, const std::string& error) {
        if (!ok) {
            return reply({503, {{"error", "the unlinking failed (" + error + "); nothing was changed; try again"}}, ""});
        }
        if (report->refused) {
            return reply({409,
                          {{"error", std::to_string(report->unfinished) +
                                         " of these participations have not finished (nobody has paid them yet); "
                                         "wait, or force it"},
                           {"unfinished", report->unfinished}},
                          ""});
        }
        {
            std::lock_guard lock(mutex_);
            for (const auto& id : report->participant_ids) {
                if (auto p = registry_.by_id(id)) {
                    registry_.remove(*p);
                    p->external_id.clear();
                    p->study_ref.clear();
                    p->session_ref.clear();
                    p->return_to.clear();
                    registry_.add(p);
                }
            }
        }
        reply({200, {{"removed", report->removed}, {"unfinished", report->unfinished}}, ""});
    };
    if (!writer_.submit(std::move(job))) {
        reply({503, {{"error", "the server is too busy; try again"}}, ""});
    }
}

} // namespace clicker::flow
