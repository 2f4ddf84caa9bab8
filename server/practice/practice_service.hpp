#pragma once
// The server side of practice phases (docs/PARTICIPANT_API.md, "Practice
// phases"): the server holds the game. It finds the participant's current
// phase through the TrainingGateway, keeps each phase attempt's state in
// memory (rebuilt from its stored rows after a restart), applies each move or
// scores each answer, stores it through the Writer and answers only after the
// commit. When the pass rule holds it ends the phase with training_finished
// and answers `ended` only after that commit too.
//
// Requests carry the page's sequence number `seq`: a number at or below the
// last accepted one is a resend and gets the current view, never a second
// row. Thread-safe; never blocks on the disk (loads run as Writer jobs).

#include "server/flow/training_gateway.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace SQLite {
class Database;
}

namespace clicker::storage {
class Writer;
}

namespace clicker::study {
struct Study;
}

namespace clicker::practice {

struct PracticeReply {
    int status = 200;
    nlohmann::json body;
};
using PracticeReplyFn = std::function<void(PracticeReply)>;

class PracticeService {
public:
    using Clock = std::function<std::int64_t()>; // microseconds since the Unix epoch

    // All three must outlive the service and every job it queued.
    PracticeService(flow::TrainingGateway& gateway, storage::Writer& writer, const study::Study& study,
                    Clock clock = {});
    ~PracticeService();
    PracticeService(const PracticeService&) = delete;
    PracticeService& operator=(const PracticeService&) = delete;

    // GET /api/practice: the current practice phase's view.
    void view(const std::string& token, PracticeReplyFn reply);
    // POST /api/practice/move {phase_index, seq, action, input, client_time_ms}
    void move(const std::string& token, const nlohmann::json& body, PracticeReplyFn reply);
    // POST /api/practice/answer {phase_index, seq, item, feedback | action, input, client_time_ms}
    void answer(const std::string& token, const nlohmann::json& body, PracticeReplyFn reply);

private:
    struct Entry;
    enum class Request { view, move, answer };

    void handle(Request request, const std::string& token, const nlohmann::json& body, PracticeReplyFn reply,
                int loads_left);
    void do_move(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, const nlohmann::json& body,
                 PracticeReplyFn reply);
    void do_answer(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, const nlohmann::json& body,
                   PracticeReplyFn reply);
    // Stores an input's row; once stored, `adopt` moves the game on (and
    // says whether the phase is passed) and the view is the reply.
    void store_input(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock,
                     std::function<void(SQLite::Database&)> apply, std::int64_t seq, nlohmann::json last,
                     const char* what, std::function<bool(Entry&)> adopt, PracticeReplyFn reply);
    void finish(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, nlohmann::json body,
                PracticeReplyFn reply);
    void load(const std::shared_ptr<Entry>& entry, std::unique_lock<std::mutex>& lock, Request request,
              const std::string& token, const nlohmann::json& body, PracticeReplyFn reply, int loads_left);
    [[nodiscard]] nlohmann::json view_of(const Entry& entry) const;

    flow::TrainingGateway& gateway_;
    storage::Writer& writer_;
    const study::Study& study_;
    Clock clock_;
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<Entry>> entries_; // by participant, phase index and attempt
};

} // namespace clicker::practice
