#include "server/simulate/simulated_page.hpp"

#include "server/protocol/server_message.hpp"

#include <algorithm>
#include <array>

namespace clicker::simulate {

using nlohmann::json;

namespace {

// web/js/training/connection.js's delays, the last repeated; a simulated
// page gives up after max_reconnects in a row without a welcome, about a
// minute (the real one keeps trying while the tab is open).
constexpr std::array<double, 5> reconnect_delays_s{0.25, 0.5, 1.0, 2.0, 4.0};
constexpr int max_reconnects = 18;

// The codes after which the real page reconnects: not the block's end, not
// a refusal for good (4xxx), not a policy violation.
bool reconnects_after(int code)
{
    return code != session::close_code::ended && code < 4000 && code != 1008;
}

} // namespace

SimulatedPage::SimulatedPage(std::shared_ptr<session::Scheduler> scheduler, PageBehaviour behaviour, std::uint64_t seed,
                             std::function<void(PageResult)> done)
    : scheduler_(std::move(scheduler)), behaviour_(std::move(behaviour)), rng_(seed), done_(std::move(done)),
      opened_(scheduler_->now())
{
    const auto judge = behaviour_.judge;
    const bool inverted = behaviour_.inverted;
    // Asked only where the judge judges (on_step), so value_or never decides.
    trainer_.emplace(
        [judge, inverted](learner::StateId s, learner::ActionId a) {
            return judge->judge(s, a).value_or(false) != inverted;
        },
        behaviour_.strategy, behaviour_.delay, learner::Rng(rng_()), behaviour_.schedule);
}

void SimulatedPage::connect(std::shared_ptr<TrainingLink> link, std::function<std::shared_ptr<TrainingLink>()> reconnect)
{
    link_ = std::move(link);
    reconnect_ = std::move(reconnect);
    link_->open(shared_from_this());
}

double SimulatedPage::page_ms() const
{
    // performance.now(): milliseconds since the page loaded.
    return 50.0 + std::chrono::duration<double, std::milli>(scheduler_->now() - opened_).count();
}

void SimulatedPage::reply(const std::string& type, json body)
{
    if (closed_ || !link_) {
        return;
    }
    link_->send(protocol::encode(type, std::move(body)));
}

void SimulatedPage::reply_reliable(const std::string& type, json body)
{
    const std::int64_t seq = next_seq_++;
    body["seq"] = seq;
    std::string text = protocol::encode(type, std::move(body));
    unacked_[seq] = text;
    if (!closed_ && link_) {
        link_->send(std::move(text));
    }
}

void SimulatedPage::after(double seconds, std::function<void()> fn)
{
    const std::uint64_t id = next_timer_++;
    auto timer = scheduler_->make_timer();
    timer->wait_until(scheduler_->now() + std::chrono::microseconds(static_cast<std::int64_t>(seconds * 1e6)),
                      [self = shared_from_this(), id, fn = std::move(fn)] {
                          // The scheduler has taken this callback out of the timer already,
                          // so the timer object may go now.
                          self->timers_.erase(id);
                          if (!self->closed_) {
                              fn();
                          }
                      });
    timers_[id] = std::move(timer);
}

void SimulatedPage::send(std::string text)
{
    const json m = json::parse(text, nullptr, false);
    if (m.is_discarded() || !m.is_object()) {
        ++result_.errors;
        return;
    }
    const std::string type = m.value("type", "");
    if (type == "welcome") {
        on_welcome(m);
    } else if (type == "step") {
        on_step(m);
    } else if (type == "ping") {
        reply("pong", {{"id", m.value("id", std::int64_t{0})}, {"t", page_ms()}});
    } else if (type == "ack") {
        if (unacked_.erase(m.value("seq", std::int64_t{-1})) > 0) {
            ++result_.acks;
        }
    } else if (type == "ended") {
        ended_ = true;
        result_.stop_reason = m.value("stop_reason", "");
        result_.passed = m.value("passed", false);
    } else if (type == "error") {
        if (result_.errors++ == 0) {
            result_.first_error = m.value("reason", "");
        }
    }
}

void SimulatedPage::on_welcome(const json& m)
{
    // After a reload the server's next seq may be ahead; never reuse a stored one.
    next_seq_ = std::max(next_seq_, m.value("next_seq", std::int64_t{0}));
    connected_ = true;
    attempt_ = 0;
    for (const auto& [seq, text] : unacked_) {
        link_->send(text);
    }
    const json block = m.value("block", json::object());
    finish_allowed_ = block.value("finish_allowed", false);
    action_input_ = block.value("input", std::string("feedback")) == "action";
    const auto& judge = behaviour_.judge;
    if (action_input_ && !suggester_ && judge->suggestible_actions() > 0) {
        const bool inverted = behaviour_.inverted;
        suggester_.emplace(
            [judge, inverted](learner::StateId s, learner::ActionId a) {
                return judge->judge(s, a).value_or(false) != inverted;
            },
            judge->suggestible_actions(), behaviour_.suggestion_error, 1.0 - behaviour_.suggest_rate,
            learner::Rng(rng_()));
    }
    state_ = judge->shown_state(m.value("state", json()));
}

void SimulatedPage::on_step(const json& m)
{
    const BlockJudge& judge = *behaviour_.judge;
    const std::int64_t index = m.value("index", std::int64_t{-1});
    const auto action = judge.action_of(m.value("action", ""));
    const auto before = judge.acted_in(m, state_);
    const auto next = judge.shown_state(m.value("state", json()));
    const double t = page_ms();
    reply("rendered", {{"step", index}, {"t", t}, {"drawn", t + 1.0}});
    ++result_.steps;
    const std::optional<bool> right = before && action ? judge.judge(*before, *action) : std::nullopt;
    if (action_input_) {
        // SfAA: the suggestion is for the agent's next action, from the state now on screen.
        if (suggester_ && next && judge.can_suggest_in(*next)) {
            if (const auto a = suggester_->suggest(*next)) {
                after(behaviour_.delay.sample(rng_), [this, index, a = *a] { suggest(index, a); });
            }
        }
    } else if (right) {
        // How fast the agent moves as the trainer sees it: the time since the previous step.
        const double factor = last_step_at_ ? behaviour_.speed.factor(
                                                  std::chrono::duration<double, std::milli>(scheduler_->now() - *last_step_at_).count())
                                            : 1.0;
        const auto response = trainer_->respond(*before, *action, factor);
        if (response.feedback != learner::Feedback::none && response.delay) {
            const int value = static_cast<int>(response.feedback);
            after(*response.delay, [this, index, value] { press(index, value); });
        }
    }
    state_ = next;
    last_step_at_ = scheduler_->now();
    if (!finish_allowed_ || finishing_) {
        return;
    }
    progress_ = judge.progress(progress_, JudgedStep{before, action, next, right && *right != behaviour_.inverted});
    if (progress_ >= behaviour_.finish_progress || result_.steps >= behaviour_.patience_steps) {
        finishing_ = true;
        after(behaviour_.delay.sample(rng_), [this, index] { finish(index); });
    }
}

// While the page reconnects its controls are off: a press then is not made.
void SimulatedPage::press(std::int64_t step, int value)
{
    if (!connected_) {
        return;
    }
    std::bernoulli_distribution key(behaviour_.key_share);
    ++result_.presses;
    reply_reliable("feedback", {{"step", step}, {"value", value},
                                {"input", key(rng_) ? "key" : "button"}, {"t", page_ms()}});
}

void SimulatedPage::suggest(std::int64_t step, learner::ActionId action)
{
    if (!connected_) {
        return;
    }
    std::bernoulli_distribution key(behaviour_.key_share);
    ++result_.suggestions;
    reply_reliable("suggest", {{"step", step}, {"action", behaviour_.judge->action_name(action)},
                               {"input", key(rng_) ? "key" : "button"}, {"t", page_ms()}});
}

void SimulatedPage::finish(std::int64_t step)
{
    if (!connected_) {
        finishing_ = false; // pressed again at a later step
        return;
    }
    reply_reliable("finish", {{"step", step}, {"t", page_ms()}});
}

bool SimulatedPage::try_reconnect(int code)
{
    if (ended_ || !reconnect_ || !reconnects_after(code) || attempt_ >= max_reconnects) {
        return false;
    }
    const double delay = reconnect_delays_s[std::min<std::size_t>(static_cast<std::size_t>(attempt_++),
                                                                  reconnect_delays_s.size() - 1)];
    after(delay, [this] {
        link_ = reconnect_();
        link_->open(shared_from_this());
    });
    return true;
}

void SimulatedPage::close(int code, std::string)
{
    if (closed_) {
        return;
    }
    connected_ = false;
    link_.reset();
    if (try_reconnect(code)) {
        return;
    }
    closed_ = true;
    result_.close_code = code;
    // Cancelling inside a timer callback is safe: each timer is erased before its own callback runs.
    for (auto& [id, timer] : timers_) {
        timer->cancel();
    }
    timers_.clear();
    scheduler_->post([self = shared_from_this()] {
        if (self->done_) {
            auto done = std::move(self->done_);
            done(self->result_);
        }
    });
}

} // namespace clicker::simulate
