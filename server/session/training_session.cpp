#include "server/session/training_session.hpp"

#include "server/net/outbox.hpp"
#include "server/net/server_context.hpp"
#include "server/protocol/server_message.hpp"
#include "server/session/session_id.hpp"
#include "server/session/state_json.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

namespace clicker::session {

using learner::cleanup::CleanupWorld;

TrainingSession::TrainingSession(net::asio::any_io_executor strand, net::ServerContext& context,
                                 std::weak_ptr<net::Outbox> outbox, ClockSource clock)
    : strand_(std::move(strand)), context_(context), outbox_(std::move(outbox)), clock_(std::move(clock)),
      timeline_(clock_), timer_(strand_), id_(new_session_id()), seed_(new_seed()),
      world_(context_.study.training.layout), positions_(world_.start())
{
}

void TrainingSession::start()
{
    ++context_.counters.sessions_started;
    const auto& block = context_.study.training;
    store(
        [id = id_, study = context_.study.name, env = block.environment, seed = seed_,
         interval = block.step_interval_ms, created = now_us()](SQLite::Database& db) {
            SQLite::Statement insert(db, "INSERT INTO sessions (session_id, study, environment, seed, "
                                         "protocol_version, step_interval_ms, created_us) VALUES (?,?,?,?,?,?,?)");
            insert.bind(1, id);
            insert.bind(2, study);
            insert.bind(3, env);
            insert.bind(4, static_cast<std::int64_t>(seed));
            insert.bind(5, protocol::version);
            insert.bind(6, interval);
            insert.bind(7, created);
            insert.exec();
        },
        [](bool) {});
    send(protocol::encode("welcome", {{"session_id", id_},
                                      {"command", block.environment},
                                      {"environment", layout_json(world_.layout())},
                                      {"state", positions_json(positions_)},
                                      {"step_interval_ms", block.step_interval_ms},
                                      {"keys", {{"reward", block.reward_key}, {"punish", block.punish_key}}}}));
    next_deadline_ = clock_.steady_now();
    schedule_next();
}

void TrainingSession::stop()
{
    stopped_ = true;
    timer_.cancel();
}

void TrainingSession::schedule_next()
{
    // Absolute deadlines: each step is due exactly one interval after the
    // previous one was due, whenever its handler ran, so lateness never
    // accumulates into drift.
    next_deadline_ += std::chrono::milliseconds(context_.study.training.step_interval_ms);
    timer_.expires_at(next_deadline_);
    timer_.async_wait([self = shared_from_this()](net::error_code ec) { self->on_deadline(ec); });
}

void TrainingSession::on_deadline(net::error_code ec)
{
    if (ec || stopped_) {
        return;
    }
    take_step();
    schedule_next();
}

void TrainingSession::take_step()
{
    const auto& script = context_.study.training.scripted_actions;
    const learner::ActionId action = script[static_cast<std::size_t>(step_index_ + 1) % script.size()];
    positions_ = world_.apply(positions_, action);
    ++step_index_;
    const std::int64_t scheduled = timeline_.to_us(next_deadline_);
    const nlohmann::json state = positions_json(positions_);
    const std::string action_name(learner::cleanup::action_name(action));
    const std::int64_t sent = now_us();
    send(protocol::encode("step", {{"index", step_index_}, {"action", action_name}, {"state", state}}));
    store(
        [id = id_, index = step_index_, action_name, state = state.dump(), scheduled, sent](SQLite::Database& db) {
            SQLite::Statement insert(db, "INSERT INTO steps (session_id, step_index, action, state, scheduled_us, "
                                         "sent_us) VALUES (?,?,?,?,?,?)");
            insert.bind(1, id);
            insert.bind(2, index);
            insert.bind(3, action_name);
            insert.bind(4, state);
            insert.bind(5, scheduled);
            insert.bind(6, sent);
            insert.exec();
        },
        [](bool) {});
}

void TrainingSession::on_feedback(const protocol::FeedbackMessage& m, std::int64_t received_us)
{
    if (m.step > step_index_) {
        send(protocol::error_message("feedback names step " + std::to_string(m.step) + " but the last step shown is " +
                                     std::to_string(step_index_)));
        return;
    }
    store(
        [id = id_, m, received_us](SQLite::Database& db) {
            // A resent press (same client_seq) is stored once.
            SQLite::Statement insert(db, "INSERT OR IGNORE INTO feedback (session_id, client_seq, step_index, value, "
                                         "input, client_time_ms, received_us) VALUES (?,?,?,?,?,?,?)");
            insert.bind(1, id);
            insert.bind(2, m.seq);
            insert.bind(3, m.step);
            insert.bind(4, m.value);
            insert.bind(5, std::string(protocol::to_string(m.input)));
            insert.bind(6, m.client_time_ms);
            insert.bind(7, received_us);
            insert.exec();
        },
        [self = shared_from_this(), seq = m.seq](bool ok) {
            self->send(ok ? protocol::ack_message(seq)
                          : protocol::error_message("feedback " + std::to_string(seq) + " was not stored; resend it"));
        });
}

void TrainingSession::send(std::string message)
{
    if (auto outbox = outbox_.lock()) {
        outbox->send(std::make_shared<const std::string>(std::move(message)));
    }
}

void TrainingSession::store(std::function<void(SQLite::Database&)> apply, std::function<void(bool ok)> then)
{
    storage::WriteJob job;
    job.apply = std::move(apply);
    // The writer thread calls done; hop back to this session's strand.
    job.done = [self = shared_from_this(), then = std::move(then)](bool ok, const std::string& error) {
        if (!ok) {
            spdlog::error("session {}: write failed: {}", self->id_, error);
            ++self->context_.counters.write_failures;
        }
        net::asio::post(self->strand_, [then, ok] { then(ok); });
    };
    if (!context_.writer->submit(std::move(job))) {
        ++context_.counters.write_failures;
        spdlog::error("session {}: the write queue is full", id_);
        net::asio::post(strand_, [then] { then(false); });
    }
}

} // namespace clicker::session
