#include "server/simulate/practice_driver.hpp"

#include "learner/sokoban/scoring.hpp"
#include "learner/trainers/action_assignment_trainer.hpp"
#include "server/simulate/control_player.hpp"

#include <chrono>
#include <random>

namespace clicker::simulate {

using nlohmann::json;
namespace http = boost::beast::http;
namespace ls = learner::sokoban;

namespace {

// What practice_client.js retries: the previous input still being saved
// (409 with retry), the rate limit, and a failed save.
bool retryable(const ApiResponse& r)
{
    return r.status == 429 || r.status == 503 || (r.status == 409 && r.body.is_object() && r.body.value("retry", false));
}

std::string answered(const std::string& what, const ApiResponse& r)
{
    return what + " answered " + std::to_string(r.status) + ": " +
           (r.body.is_discarded() ? std::string("(not JSON)") : r.body.dump());
}

} // namespace

PracticeDriver::PracticeDriver(std::shared_ptr<session::Scheduler> scheduler, ApiCall call, PracticeBehaviour behaviour,
                               std::uint64_t seed, std::function<void(PracticeResult)> done)
    : scheduler_(std::move(scheduler)), call_(std::move(call)), behaviour_(behaviour), rng_(seed),
      done_(std::move(done)), timer_(scheduler_->make_timer()), opened_(scheduler_->now())
{
}

double PracticeDriver::page_ms() const
{
    return 50.0 + std::chrono::duration<double, std::milli>(scheduler_->now() - opened_).count();
}

void PracticeDriver::start()
{
    call_(http::verb::get, "/api/practice", json(),
          [self = shared_from_this()](const ApiResponse& r) { self->on_view(r, "GET /api/practice"); });
}

void PracticeDriver::on_view(const ApiResponse& r, const std::string& what)
{
    if (r.status != 200 || !r.body.is_object()) {
        return end(answered(what, r));
    }
    const json& view = r.body;
    if (!judge_) {
        const auto layout = parse_sokoban_environment(view.value("environment", json()));
        if (!layout) {
            return end(what + " did not show a Sokoban maze");
        }
        judge_.emplace(std::make_shared<const ls::World>(*layout));
    }
    seq_ = std::max(seq_, view.value("seq", std::int64_t{-1}));
    if (view.contains("last") && !view.value("duplicate", false)) {
        ++result_.inputs;
    }
    if (view.value("ended", false)) {
        return end();
    }
    if (result_.inputs >= behaviour_.max_inputs) {
        return end("the practice phase had not ended after " + std::to_string(result_.inputs) + " inputs");
    }
    next_input(view);
}

void PracticeDriver::next_input(const json& view)
{
    const std::string type = view.value("type", "");
    auto body = type == "practice_control" ? control_input(view) : feedback_input(view);
    if (!body) {
        return end("no input fits the " + type + " view " + view.value("state", json()).dump());
    }
    (*body)["phase_index"] = view.value("phase_index", -1);
    (*body)["input"] = std::bernoulli_distribution(behaviour_.key_share)(rng_) ? "key" : "button";
    const std::string target = type == "practice_control" ? "/api/practice/move" : "/api/practice/answer";
    const double seconds =
        std::uniform_real_distribution<double>(behaviour_.input_seconds_min, behaviour_.input_seconds_max)(rng_);
    timer_->wait_until(scheduler_->now() + std::chrono::microseconds(static_cast<std::int64_t>(seconds * 1e6)),
                       [self = shared_from_this(), target, body = std::move(*body)]() mutable {
                           body["seq"] = ++self->seq_;
                           body["client_time_ms"] = self->page_ms();
                           self->send(target, body, 8);
                       });
}

std::optional<json> PracticeDriver::control_input(const json& view)
{
    const auto s = judge_->shown_state(view.value("state", json()));
    const json control = view.value("control", json::object());
    if (!s) {
        return std::nullopt;
    }
    const bool win = control.value("wins", 0) < control.value("wins_needed", 0);
    auto move = win ? move_to_win(judge_->world(), *s, rng_) : move_to_lose(judge_->world(), *s, rng_);
    if (!move) {
        // No deadlock is reachable without winning first: win this game, lose the next.
        move = move_to_win(judge_->world(), *s, rng_);
    }
    if (!move) {
        return std::nullopt;
    }
    return json{{"action", judge_->action_name(*move)}};
}

std::optional<json> PracticeDriver::feedback_input(const json& view)
{
    const json feedback = view.value("feedback", json::object());
    const json item = feedback.value("item", json::object());
    const auto s = judge_->shown_state(item.value("state", json()));
    if (!s || judge_->world().is_terminal(*s)) {
        return std::nullopt;
    }
    const bool wrong = std::bernoulli_distribution(behaviour_.error_rate)(rng_);
    json body{{"item", item.value("number", std::int64_t{-1})}};
    if (feedback.value("method", "") == "sfaa") {
        // Raza's action-assignment trainer with no silence: an optimal move,
        // or with the error rate a random non-optimal one.
        const auto& world = judge_->world();
        learner::trainers::ActionAssignmentTrainer trainer(
            [&world](learner::StateId st, learner::ActionId a) { return world.is_optimal(st, a); },
            judge_->suggestible_actions(), wrong ? 1.0 : 0.0, 0.0, learner::Rng(rng_()));
        const auto a = trainer.suggest(*s);
        if (!a) {
            return std::nullopt;
        }
        body["action"] = judge_->action_name(*a);
    } else {
        const auto a = judge_->action_of(item.value("action", ""));
        if (!a) {
            return std::nullopt;
        }
        // The server's own oracle decides which press is correct.
        const bool reward_right = ls::feedback_correct(judge_->world(), *s, *a, learner::Feedback::reward);
        body["feedback"] = reward_right != wrong ? "reward" : "punish";
    }
    return body;
}

void PracticeDriver::send(const std::string& target, const json& body, int retries_left)
{
    call_(http::verb::post, target, body, [self = shared_from_this(), target, body, retries_left](const ApiResponse& r) {
        if (retryable(r) && retries_left > 0) {
            // As practice_client.js: the same input (same seq) again after a pause.
            self->timer_->wait_until(self->scheduler_->now() + std::chrono::milliseconds(250),
                                     [self, target, body, retries_left] { self->send(target, body, retries_left - 1); });
            return;
        }
        if (r.status == 409 && r.body.is_object() && r.body.contains("view")) {
            // Not the item shown: answer the one the server shows.
            return self->on_view(ApiResponse{200, r.body["view"], {}}, "POST " + target);
        }
        self->on_view(r, "POST " + target);
    });
}

void PracticeDriver::end(std::string problem)
{
    timer_->cancel();
    result_.problem = std::move(problem);
    if (done_) {
        auto done = std::move(done_);
        done(result_);
    }
}

} // namespace clicker::simulate
