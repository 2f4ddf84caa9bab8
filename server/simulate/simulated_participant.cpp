#include "server/simulate/simulated_participant.hpp"

#include "server/simulate/page_answers.hpp"
#include "server/simulate/practice_driver.hpp"

#include "server/practice/practice_block.hpp"
#include "server/session/peer.hpp"
#include "server/study/study.hpp"

#include <random>

namespace clicker::simulate {

using nlohmann::json;
namespace http = boost::beast::http;

namespace {

// The count the block's judge must reach before "Finish training"
// (BlockJudge::progress): Cleanup counts steps at the goal and finishes after
// more than finish_after_goal_steps of them; chase counts a run of right actions.
int finish_progress(const TrainerConfig& t, const std::string& domain)
{
    return domain == "chase" ? t.finish_after_correct_steps : t.finish_after_goal_steps + 1;
}

} // namespace

SimulatedParticipant::SimulatedParticipant(Services services, int number, std::uint64_t seed,
                                           std::function<void(ParticipantRecord)> done, std::string id_prefix)
    : services_(std::move(services)), rng_(seed), id_prefix_(std::move(id_prefix)), done_(std::move(done)),
      think_timer_(services_.scheduler->make_timer())
{
    const TrainerConfig& t = *services_.trainers;
    record_.number = number;
    // One person, kept for the whole participation (docs/SIMULATE.md, "Trainer populations").
    profile_ = effective_population(t).draw(rng_);
    record_.strategy = profile_.type;
    record_.understood = std::bernoulli_distribution(t.verification_pass)(rng_);
    sees_colours_ = std::bernoulli_distribution(t.screening_pass)(rng_);
}

void SimulatedParticipant::call(http::verb method, const std::string& target, const json& body,
                                std::function<void(ApiResponse)> then)
{
    auto scheduler = services_.scheduler;
    // The answer may follow a write, whose completion virtual time waits for
    // (session/virtual_writes.hpp), or come off the network (--connect);
    // the rest runs back on the scheduler.
    services_.transport->call(method, target, body.is_null() ? std::string() : body.dump(), cookie_,
                        [self = shared_from_this(), scheduler, then = std::move(then)](ApiResponse r) {
                            scheduler->post([self, scheduler, then, r = std::move(r)] {
                                if (!r.cookie.empty()) {
                                    self->cookie_ = r.cookie;
                                }
                                then(r);
                            });
                        });
}

void SimulatedParticipant::start()
{
    const std::string pid = "SIM" + id_prefix_ + "P" + std::to_string(100000 + record_.number);
    const std::string query = "PROLIFIC_PID=" + pid + "&STUDY_ID=simulated&SESSION_ID=session-" + pid;
    call(http::verb::post, "/api/participants", {{"query", query}}, [self = shared_from_this()](const ApiResponse& r) {
        if (r.status != 200 || !r.body.is_object() || !r.body.contains("view")) {
            return self->stop("POST /api/participants answered " + std::to_string(r.status) + ": " +
                              (r.body.is_discarded() ? std::string("(not JSON)") : r.body.dump()));
        }
        self->show(r.body["view"]);
    });
}

void SimulatedParticipant::refresh()
{
    call(http::verb::get, "/api/flow", json(), [self = shared_from_this()](const ApiResponse& r) {
        if (r.status != 200 || !r.body.is_object()) {
            return self->stop("GET /api/flow answered " + std::to_string(r.status));
        }
        self->show(r.body);
    });
}

void SimulatedParticipant::show(const json& view)
{
    record_.status = view.value("status", "");
    const json phase = view.value("phase", json::object());
    const std::string type = phase.value("type", "");
    if (type == "outcome" || type == "completion" || type.empty()) {
        return stop();
    }
    // A page that comes back unchanged more than a few times means the
    // simulation and the server disagree: stop instead of looping.
    const int index = phase.value("index", -1);
    const int attempt = phase.value("attempt", 0);
    repeats_ = (index == last_index_ && attempt == last_attempt_) ? repeats_ + 1 : 0;
    last_index_ = index;
    last_attempt_ = attempt;
    if (repeats_ > 3) {
        return stop("phase " + std::to_string(index) + " (" + type + ") did not advance");
    }
    const study::PhaseKind* kind = services_.phase_kinds->find(type);
    if (kind && kind->ends() == study::PhaseEnd::practice) {
        return run_practice(phase);
    }
    if (kind && kind->ends() == study::PhaseEnd::agent) {
        return run_block(phase);
    }
    const TrainerConfig& t = *services_.trainers;
    const double seconds = std::uniform_real_distribution<double>(t.page_seconds_min, t.page_seconds_max)(rng_);
    think_timer_->wait_until(services_.scheduler->now() + std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000)),
                             [self = shared_from_this(), phase, seconds] {
                                 (void)seconds;
                                 self->submit(phase);
                             });
}

void SimulatedParticipant::submit(const json& phase)
{
    const TrainerConfig& t = *services_.trainers;
    study::SimulatedReader reader;
    reader.agree = !std::bernoulli_distribution(t.decline_consent)(rng_);
    reader.sees_colours = sees_colours_;
    reader.time_on_page_ms = std::uniform_real_distribution<double>(t.page_seconds_min, t.page_seconds_max)(rng_) * 1000.0;
    const json body = answer_phase(*services_.phase_kinds, phase, reader, rng_);
    const int index = phase.value("index", 0);
    ++record_.pages;
    call(http::verb::post, "/api/phases/" + std::to_string(index), body,
         [self = shared_from_this(), index](const ApiResponse& r) {
             if (r.status != 200 || !r.body.is_object() || !r.body.contains("view")) {
                 return self->stop("POST /api/phases/" + std::to_string(index) + " answered " + std::to_string(r.status) +
                                   ": " + (r.body.is_discarded() ? std::string("(not JSON)") : r.body.dump()));
             }
             self->show(r.body["view"]);
         });
}

void SimulatedParticipant::run_block(const json& phase)
{
    auto opening = services_.transport->open_training(cookie_, phase);
    if (!opening.link) {
        return stop(opening.problem);
    }
    auto judge = services_.judges->for_block(opening.block);
    if (!judge) {
        return stop("the simulated trainer cannot judge a " + opening.block.value("domain", std::string("?")) +
                    " block yet");
    }
    const TrainerConfig& t = *services_.trainers;
    PageBehaviour behaviour;
    behaviour.judge = std::move(judge);
    behaviour.strategy = profile_.strategy;
    behaviour.schedule = profile_.block_schedule(rng_);
    behaviour.speed = profile_.speed;
    behaviour.inverted = !record_.understood;
    behaviour.delay = profile_.delay;
    behaviour.key_share = t.key_presses;
    behaviour.finish_progress = finish_progress(t, opening.block.value("domain", std::string()));
    behaviour.patience_steps = t.patience_steps;
    // SfAA: the population's per-trainer rates where it models them, else the fixed ones.
    behaviour.suggestion_error = profile_.suggestion_error.value_or(t.action_assignment.error_rate);
    behaviour.suggest_rate = profile_.suggest_rate.value_or(t.action_assignment.suggest_rate);
    ++record_.blocks;
    auto page = std::make_shared<SimulatedPage>(services_.scheduler, behaviour, rng_(),
                                                [self = shared_from_this()](PageResult r) {
                                                    auto& sum = self->record_.totals;
                                                    sum.steps += r.steps;
                                                    sum.presses += r.presses;
                                                    sum.suggestions += r.suggestions;
                                                    sum.acks += r.acks;
                                                    if (sum.errors == 0 && r.errors > 0) {
                                                        sum.first_error = r.first_error;
                                                    }
                                                    sum.errors += r.errors;
                                                    sum.stop_reason = r.stop_reason;
                                                    // As the real page: "ended" finishes the block whatever
                                                    // the socket does next, and "no training open" (the flow
                                                    // moved on while the page was away) reloads the flow.
                                                    const bool heard_end = r.close_code == session::close_code::ended ||
                                                                           !r.stop_reason.empty();
                                                    if (!heard_end && r.close_code != session::close_code::no_training) {
                                                        return self->stop("the training socket closed with code " +
                                                                          std::to_string(r.close_code));
                                                    }
                                                    self->refresh();
                                                });
    page->connect(std::move(opening.link), std::move(opening.reconnect));
}

void SimulatedParticipant::run_practice(const json& phase)
{
    const auto& a = services_.trainers->action_assignment;
    PracticeBehaviour behaviour;
    behaviour.error_rate = a.practice_error_rate;
    behaviour.input_seconds_min = a.input_seconds_min;
    behaviour.input_seconds_max = a.input_seconds_max;
    behaviour.key_share = services_.trainers->key_presses;
    const bool feedback = phase.value("type", "") == "practice_feedback";
    auto driver = std::make_shared<PracticeDriver>(
        services_.scheduler,
        [self = shared_from_this()](http::verb method, const std::string& target, const json& body,
                                    std::function<void(ApiResponse)> then) {
            self->call(method, target, body, std::move(then));
        },
        behaviour, rng_(), [self = shared_from_this(), feedback](const PracticeResult& r) {
            self->record_.practice_inputs += r.inputs;
            if (!r.problem.empty()) {
                return self->stop(r.problem);
            }
            // The practice says "Correct." or "Not correct." after every
            // answer, so whoever passed it judges the training the right way round.
            if (feedback) {
                self->record_.understood = true;
            }
            self->refresh();
        });
    driver->start();
}

void SimulatedParticipant::stop(std::string problem)
{
    think_timer_->cancel();
    record_.problem = std::move(problem);
    if (done_) {
        auto done = std::move(done_);
        done(record_);
    }
}

} // namespace clicker::simulate
