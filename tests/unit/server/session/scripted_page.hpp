#pragma once
// What the session tests share: a scripted page (a Peer that records what
// the server sent, answers pings, and presses at chosen virtual times) and a
// fixture with a real SQLite file behind a real Writer.
#include "support/temp_dir.hpp"

#include "server/session/peer.hpp"
#include "server/session/training_session.hpp"
#include "server/session/virtual_scheduler.hpp"
#include "server/session/virtual_writes.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study_resources.hpp"
#include "server/training/plan_cache.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <gtest/gtest.h>

#include <optional>

namespace clicker::testing {

using nlohmann::json;
using std::chrono::milliseconds;

inline const study::StudyResources& resources()
{
    static const study::StudyResources r = [] {
        study::StudyResources out;
        out.environments = learner::cleanup::load_environments(std::filesystem::path(CLICKER_SOURCE_DIR) /
                                                               "studies/need-for-speed/environments.json");
        return out;
    }();
    return r;
}

// A page: records what the server sent, answers pings, and can press keys
// at chosen virtual times.
class ScriptedPage : public session::Peer, public std::enable_shared_from_this<ScriptedPage> {
public:
    explicit ScriptedPage(session::VirtualScheduler& s) : scheduler_(s) {}
    void send(std::string text) override
    {
        json m = json::parse(text);
        if (m["type"] == "ping") {
            reply({{"v", 1}, {"type", "pong"}, {"id", m["id"]}, {"t", 1000.0}});
        }
        if (m["type"] == "step" && on_step) {
            on_step(m);
        }
        messages.push_back(std::move(m));
    }
    void close(int code, std::string) override { closed_with = code; }
    void reply(const json& m)
    {
        if (const auto s = session.lock()) {
            s->receive(this, m.dump());
        }
    }
    // Sends feedback `delay` after now.
    void press_after(milliseconds delay, std::int64_t step, int value)
    {
        const std::int64_t seq = next_seq++;
        send_after(delay, {{"v", 1}, {"type", "feedback"}, {"seq", seq}, {"step", step}, {"value", value},
                           {"input", "key"}, {"t", 5.0}});
    }
    // Sends an action suggestion `delay` after now.
    void suggest_after(milliseconds delay, std::int64_t step, const std::string& action)
    {
        const std::int64_t seq = next_seq++;
        send_after(delay, {{"v", 1}, {"type", "suggest"}, {"seq", seq}, {"step", step}, {"action", action},
                           {"input", "key"}, {"t", 5.0}});
    }
    // Sends any message `delay` after now.
    void send_after(milliseconds delay, json m)
    {
        auto timer = std::shared_ptr<session::Timer>(scheduler_.make_timer());
        timers_.push_back(timer);
        timer->wait_until(scheduler_.now() + delay, [this, m = std::move(m)] { reply(m); });
    }
    [[nodiscard]] std::vector<json> of_type(const std::string& type) const
    {
        std::vector<json> out;
        for (const auto& m : messages) {
            if (m["type"] == type) {
                out.push_back(m);
            }
        }
        return out;
    }

    // Weak, as a WebSocket connection's peer is: the session holds its
    // peer, so a peer that owned its session would keep both alive forever.
    std::weak_ptr<session::TrainingSession> session;
    std::function<void(const json&)> on_step;
    std::vector<json> messages;
    int closed_with = 0;
    std::int64_t next_seq = 0;

private:
    session::VirtualScheduler& scheduler_;
    std::vector<std::shared_ptr<session::Timer>> timers_;
};

class SessionTest : public ::testing::Test {
public: // the shared helpers of the test files use these too

    void SetUp() override
    {
        dir_ = clicker::testing::fresh_temp_dir("session");
        writer_ = std::make_unique<storage::Writer>(dir_ / "db.sqlite", 10000);
    }
    void TearDown() override { writer_->stop(); }

    std::shared_ptr<session::TrainingSession> make_session(const json& block, session::VirtualScheduler& s,
                                                           std::uint64_t seed = 42)
    {
        return make_session(block, s, std::shared_ptr<session::VirtualScheduler>(&s, [](auto*) {}), seed);
    }

    // The session runs on `runs_on` (a test's wrapper around s, say), while
    // its writes complete under s's virtual time (a test's schedulers run
    // one after another, never at once).
    std::shared_ptr<session::TrainingSession> make_session(const json& block, session::VirtualScheduler& s,
                                                           std::shared_ptr<session::Scheduler> runs_on,
                                                           std::uint64_t seed = 42,
                                                           flow::TrainingGateway* gateway = nullptr)
    {
        flow::TrainingAssignment a{"participant-1", 3, "training", block, seed, 0};
        session::route_to_virtual_time(*writer_, s);
        session::SessionServices services{writer_.get(), gateway, &plans_, &resources(), nullptr, nullptr};
        return std::make_shared<session::TrainingSession>(services, a, std::move(runs_on));
    }

    // A session on `block`, started, with a scripted page attached.
    struct Attached {
        std::shared_ptr<ScriptedPage> page;
        std::shared_ptr<session::TrainingSession> session;
    };
    Attached start_attached(const json& block, session::VirtualScheduler& s, std::uint64_t seed = 42)
    {
        Attached a{std::make_shared<ScriptedPage>(s), make_session(block, s, seed)};
        a.page->session = a.session;
        a.session->start();
        a.session->attach(a.page);
        return a;
    }

    SQLite::Database db() { return SQLite::Database((dir_ / "db.sqlite").string(), SQLite::OPEN_READONLY); }

    std::filesystem::path dir_;
    std::unique_ptr<storage::Writer> writer_;
    training::PlanCache plans_{1};
};

// A scripted learner (east, west, east, ...) in the tutorial house at a fixed
// speed, with "Finish training" offered; finish_after_steps adds a minimum.
inline json scripted_block(int interval_ms, int max_steps, std::optional<int> finish_after_steps = std::nullopt)
{
    json stop = {{"max_steps", max_steps}, {"finish_button", true}};
    if (finish_after_steps) {
        stop["finish_after"] = {{"steps", *finish_after_steps}};
    }
    return {{"domain", "cleanup"},
            {"environment", "Move to the blue room"},
            {"learner", {{"type", "scripted"}, {"script", {"east", "west"}}}},
            {"speed", {{"model", "fixed"}, {"interval_ms", interval_ms}}},
            {"stop", stop}};
}

} // namespace clicker::testing
