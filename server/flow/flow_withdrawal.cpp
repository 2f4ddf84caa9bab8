// FlowEngine's withdrawal and unlinking (flow_engine.hpp). Both run their
// SQL as writer jobs, so they are ordered with every other write: whatever
// the participant's page had queued before the withdrawal is stored, and
// then deleted with the rest. A withdrawal is three steps: find the
// participant (a job), forget them here and stop their live training, then
// delete (a job).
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
    find.done = [this, found, problem, reason = std::move(request.reason), by = std::move(withdrawn_by),
                 end_live = std::move(end_live), reply](bool ok, const std::string& error) mutable {
        if (!ok) {
            spdlog::warn("withdrawal: the participant could not be looked up: {}", error);
            return reply({503, {{"error", "the database could not be read; nothing was deleted; try again"}}, ""});
        }
        if (!*found) {
            return reply({404, {{"error", *problem}}, ""});
        }
        forget_and_stop(**found, std::move(reason), std::move(by), end_live, std::move(reply));
    };
    if (!writer_.submit(std::move(find))) {
        reply({503, {{"error", "the server is too busy to look the participant up; try again"}}, ""});
    }
}

void FlowEngine::forget_and_stop(withdrawal::Found who, std::string reason, std::string by,
                                 const EndLiveTraining& end_live, ReplyFn reply)
{
    std::shared_ptr<Participant> held;
    {
        std::lock_guard lock(mutex_);
        // From now on no load brings them back, and a completion still holding them changes nothing (replace).
        withdrawn_.insert(who.participant_id);
        if (auto p = registry_.by_id(who.participant_id)) {
            count_in_fill(*p, -1);
            registry_.remove(*p);
            held = std::move(p);
        }
    }
    // The live session stops (and stops writing) before the delete is queued.
    const std::string id = who.participant_id;
    end_live(id, [this, who = std::move(who), held, reason = std::move(reason), by = std::move(by),
                  reply = std::move(reply)]() mutable {
        erase_withdrawn(std::move(who), std::move(held), std::move(reason), std::move(by), std::move(reply));
    });
}

void FlowEngine::erase_withdrawn(withdrawal::Found who, std::shared_ptr<Participant> held, std::string reason,
                                 std::string by, ReplyFn reply)
{
    auto deleted = std::make_shared<std::size_t>(0);
    auto erased = std::make_shared<std::optional<withdrawal::Found>>();
    storage::WriteJob erase;
    erase.apply = [deleted, erased, id = who.participant_id, reason = std::move(reason), by = std::move(by),
                   now = clock_()](SQLite::Database& db) {
        // Read again: the status may have changed since the lookup.
        std::string missing;
        withdrawal::Target again;
        again.participant_id = id;
        *erased = withdrawal::find_participant(db, again, missing);
        if (*erased) {
            *deleted = withdrawal::erase_participant(db, **erased, reason, by, now);
        }
    };
    erase.done = [this, who, held, deleted, erased, reply](bool stored, const std::string& why) {
        std::unique_lock lock(mutex_);
        // Every job queued before the delete has completed by now (the writer
        // keeps their order), so the id need not be held any longer: a later
        // load finds nothing, or, if the delete failed, the participant as they were.
        withdrawn_.erase(who.participant_id);
        if (!stored) {
            if (held) {
                count_in_fill(*held, +1);
                registry_.add(held);
            }
            lock.unlock();
            spdlog::error("withdrawal of participant {} failed: {}", who.participant_id, why);
            return reply({503, {{"error", "the delete failed (" + why + "); nothing was deleted; try again"}}, ""});
        }
        if (!held && *erased && (*erased)->study == study_.name) {
            Participant gone;
            gone.cell = (*erased)->cell;
            gone.status = parse_status((*erased)->status).value_or(Status::started);
            count_in_fill(gone, -1);
        }
        lock.unlock();
        if (participant_done_) {
            participant_done_(who.participant_id);
        }
        spdlog::info("participant {} withdrawn from {}: {} rows deleted", who.participant_id, who.study, *deleted);
        reply({200, {{"withdrawn", who.participant_id}, {"study", who.study}, {"rows_deleted", *deleted}}, ""});
    };
    const auto refused = erase.done;
    if (!writer_.submit(std::move(erase))) {
        refused(false, "the write queue is full");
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
                    registry_.remove(*p); // its panel-id index entry goes with it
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
