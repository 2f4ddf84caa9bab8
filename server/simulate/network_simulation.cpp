#include "server/simulate/network_simulation.hpp"

#include "server/session/asio_scheduler.hpp"
#include "server/session/lateness_histogram.hpp"
#include "server/simulate/http_exchange.hpp"
#include "server/simulate/judge_cache.hpp"
#include "server/simulate/network_transport.hpp"
#include "server/simulate/simulation.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"
#include "server/training/plan_cache.hpp"

#include <charconv>
#include <chrono>
#include <condition_variable>
#include <future>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

namespace clicker::simulate {

namespace asio = net::asio;
namespace http = net::http;
using nlohmann::json;

namespace {

constexpr std::chrono::seconds health_timeout{10};

// One request on its own connection, waited for.
http::response<http::string_body> exchange(asio::io_context& ioc, const WsTarget& server,
                                           http::request<http::string_body> req)
{
    req.set(http::field::host, server.host);
    req.set(http::field::user_agent, "clicker-simulate");
    req.keep_alive(false);
    req.prepare_payload();
    std::promise<std::pair<std::optional<http::response<http::string_body>>, std::string>> answered;
    auto answer = answered.get_future();
    HttpExchange::run(ioc, server.endpoint, std::move(req), health_timeout,
                      [&answered](std::optional<http::response<http::string_body>> res, std::string error) {
                          answered.set_value({std::move(res), std::move(error)});
                      });
    auto [res, error] = answer.get();
    if (!res) {
        throw std::runtime_error("cannot reach clicker serve at " + server.host + ": " + error);
    }
    return std::move(*res);
}

// Signs in as a researcher; returns the session cookie ("name=value").
std::string sign_in(asio::io_context& ioc, const WsTarget& server, const NetworkOptions& options)
{
    http::request<http::string_body> req{http::verb::post, "/api/researcher/sign-in", 11};
    req.set(http::field::content_type, "application/json");
    req.body() = json{{"name", options.researcher}, {"password", options.password}}.dump();
    const auto res = exchange(ioc, server, std::move(req));
    const std::string set_cookie(res[http::field::set_cookie]);
    if (res.result() != http::status::ok || set_cookie.empty()) {
        throw std::runtime_error("signing in as researcher '" + options.researcher + "' failed (" +
                                 std::to_string(res.result_int()) + "): " + res.body());
    }
    return set_cookie.substr(0, set_cookie.find(';'));
}

// The full health report with a researcher's cookie; without one, the public
// /healthz (only its status: it proves the server answers).
json get_health(asio::io_context& ioc, const WsTarget& server, const std::string& cookie)
{
    const std::string target = cookie.empty() ? "/healthz" : "/api/researcher/health";
    http::request<http::string_body> req{http::verb::get, target, 11};
    if (!cookie.empty()) {
        req.set(http::field::cookie, cookie);
    }
    const auto res = exchange(ioc, server, std::move(req));
    auto j = json::parse(res.body(), nullptr, false);
    if (!j.is_object() || !j.contains("status")) {
        throw std::runtime_error("http://" + server.host + target +
                                 " did not answer JSON: is it clicker serve?");
    }
    return j;
}

// A counter in the health report, or 0 (json::value would throw on a wrong type).
std::int64_t counter(const json& j, const json::json_pointer& at)
{
    return j.contains(at) && j[at].is_number_integer() ? j[at].get<std::int64_t>() : 0;
}

// Joins the client's I/O threads however the run ends.
struct IoThreads {
    asio::io_context& ioc;
    asio::executor_work_guard<asio::io_context::executor_type> guard;
    std::vector<std::thread> threads;

    IoThreads(asio::io_context& context, int n) : ioc(context), guard(asio::make_work_guard(context))
    {
        for (int i = 0; i < n; ++i) {
            threads.emplace_back([this] { ioc.run(); });
        }
    }
    // Lets the threads return once every connection and timer is done.
    void drain()
    {
        guard.reset();
        for (auto& t : threads) {
            t.join();
        }
        threads.clear();
    }
    ~IoThreads()
    {
        if (!threads.empty()) {
            ioc.stop();
            drain();
        }
    }
    IoThreads(const IoThreads&) = delete;
    IoThreads& operator=(const IoThreads&) = delete;
};

} // namespace

std::optional<NetworkOptions> parse_connect_url(const std::string& url)
{
    const std::string scheme = "ws://";
    if (url.rfind(scheme, 0) != 0) {
        return std::nullopt;
    }
    std::string rest = url.substr(scheme.size());
    if (!rest.empty() && rest.back() == '/') {
        rest.pop_back();
    }
    // The port follows the last colon; an IPv6 host is in brackets.
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos || colon == 0) {
        return std::nullopt;
    }
    NetworkOptions o;
    o.host = rest.substr(0, colon);
    o.port = rest.substr(colon + 1);
    if (o.host.size() > 2 && o.host.front() == '[' && o.host.back() == ']') {
        o.host = o.host.substr(1, o.host.size() - 2);
    } else if (o.host.find_first_of(":/[]@?#") != std::string::npos) {
        return std::nullopt;
    }
    unsigned port = 0;
    const auto [end, ec] = std::from_chars(o.port.data(), o.port.data() + o.port.size(), port);
    if (ec != std::errc{} || end != o.port.data() + o.port.size() || port == 0 || port > 65535) {
        return std::nullopt;
    }
    return o;
}

NetworkSimulationResult run_network_simulation(const SimulationConfig& config, const NetworkOptions& options,
                                               const std::function<void(int, int)>& progress)
{
    const auto wall_start = std::chrono::steady_clock::now();
    const study::Study study = load_simulated_study(config);
    // The simulated humans judge with the exact planner on the study's own environments.
    training::PlanCache plans{1};
    JudgeCache judges(plans, study.resources);

    asio::io_context ioc(options.threads);
    net::error_code ec;
    net::tcp::resolver resolver(ioc);
    const auto found = resolver.resolve(options.host, options.port, ec);
    if (ec || found.empty()) {
        throw std::runtime_error("cannot resolve " + options.host + ": " + ec.message());
    }
    const std::string host_header = (options.host.find(':') != std::string::npos ? "[" + options.host + "]" : options.host) +
                                    ":" + options.port;
    const WsTarget server{found.begin()->endpoint(), host_header};

    NetworkSimulationResult result;
    LoadStats stats;
    std::mutex mutex;
    std::condition_variable all_done;
    int finished = 0;
    auto last_end = std::chrono::steady_clock::now();
    result.run.participants.resize(static_cast<std::size_t>(config.participants));
    // Declared after ioc and before the threads: destroyed after the threads
    // are joined and before ioc, whose timers and sockets they hold.
    std::vector<std::unique_ptr<NetworkTransport>> transports;
    std::vector<std::shared_ptr<SimulatedParticipant>> people;
    std::vector<std::unique_ptr<session::Timer>> arrivals;
    IoThreads io(ioc, options.threads);

    const std::string cookie = options.researcher.empty() ? std::string() : sign_in(ioc, server, options);
    const json health_before = get_health(ioc, server, cookie);
    result.server_side = !cookie.empty();
    const std::string server_study = health_before.contains("study") && health_before["study"].is_string()
                                         ? health_before["study"].get<std::string>()
                                         : std::string();
    if (result.server_side && server_study != study.name) {
        throw std::runtime_error("the server runs the study \"" + server_study + "\", not \"" + study.name +
                                 "\" (" + config.study_dir.string() + "); give --study the server's study folder");
    }

    std::mt19937_64 rng(config.seed);
    std::exponential_distribution<double> gap(options.arrivals_per_second > 0 ? options.arrivals_per_second : 1.0);
    // Prolific ids carry the seed and the run's start, so runs against one server never collide.
    const auto unix_s =
        std::chrono::duration_cast<std::chrono::seconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    const std::string id_prefix = "S" + std::to_string(config.seed) + "R" + std::to_string(unix_s);
    const auto start = std::chrono::steady_clock::now();
    double arrival_s = 0.0;
    for (int i = 0; i < config.participants; ++i) {
        const std::uint64_t seed = rng();
        // One strand per participant: its pages, timers and the answers of its connections.
        auto scheduler = std::make_shared<session::AsioScheduler>(ioc.get_executor());
        transports.push_back(std::make_unique<NetworkTransport>(ioc, server, scheduler, stats));
        Services services{transports.back().get(), scheduler, &judges, &config.trainers, study.phase_kinds};
        auto person = std::make_shared<SimulatedParticipant>(
            services, i, seed,
            [&, i](ParticipantRecord r) {
                const std::lock_guard lock(mutex);
                result.run.participants[static_cast<std::size_t>(i)] = std::move(r);
                last_end = std::max(last_end, std::chrono::steady_clock::now());
                ++finished;
                if (progress) {
                    progress(finished, config.participants);
                }
                all_done.notify_all();
            },
            id_prefix);
        people.push_back(person);
        auto timer = scheduler->make_timer();
        timer->wait_until(start + std::chrono::microseconds(static_cast<std::int64_t>(arrival_s * 1e6)),
                          [person] { person->start(); });
        arrivals.push_back(std::move(timer));
        if (options.arrivals_per_second > 0) {
            arrival_s += gap(rng);
        }
    }
    {
        // Every participant ends: each block is bounded by the trainers'
        // patience and every network operation by a timeout.
        std::unique_lock lock(mutex);
        all_done.wait(lock, [&] { return finished == config.participants; });
    }
    const json health_after = get_health(ioc, server, cookie);
    io.drain();
    arrivals.clear();
    people.clear();
    transports.clear();

    result.load = stats.report();
    result.server_lateness = lateness_between(health_before, health_after);
    static const json::json_pointer jobs_at("/db/committed_jobs");
    static const json::json_pointer transactions_at("/db/transactions");
    static const json::json_pointer failed_at("/db/failed_jobs");
    static const json::json_pointer rejected_at("/messages_rejected");
    result.run.write_jobs = static_cast<std::size_t>(counter(health_after, jobs_at) - counter(health_before, jobs_at));
    result.run.transactions =
        static_cast<std::size_t>(counter(health_after, transactions_at) - counter(health_before, transactions_at));
    result.server_failed_writes = counter(health_after, failed_at) - counter(health_before, failed_at);
    result.server_rejected_messages = counter(health_after, rejected_at) - counter(health_before, rejected_at);

    auto& run = result.run;
    for (const auto& r : run.participants) {
        ++run.statuses[r.status.empty() ? "(none)" : r.status];
        run.steps += r.totals.steps;
        run.presses += r.totals.presses;
        run.acknowledged += r.totals.acks;
        if (run.protocol_errors == 0 && r.totals.errors > 0) {
            run.first_protocol_error = r.totals.first_error;
        }
        run.protocol_errors += r.totals.errors;
        if (!r.problem.empty()) {
            run.problems.push_back("participant " + std::to_string(r.number) + ": " + r.problem);
        }
    }
    run.virtual_seconds = std::chrono::duration<double>(last_end - start).count();
    run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
}

ServerLateness lateness_between(const json& before, const json& after)
{
    static const json::json_pointer fine_at("/training/step_lateness/fine");
    static const json::json_pointer max_at("/training/step_lateness/max_us");
    ServerLateness s;
    // (upper bound, count) of each fine bucket, after less before; the open bucket separately.
    const auto read = [](const json& report, std::map<std::int64_t, std::int64_t>& into, std::int64_t sign) {
        if (!report.contains(fine_at) || !report[fine_at].is_object()) {
            return std::int64_t{0};
        }
        const json& fine = report[fine_at];
        if (fine.contains("counts") && fine["counts"].is_array()) {
            for (const auto& pair : fine["counts"]) {
                if (pair.is_array() && pair.size() == 2 && pair[0].is_number_integer() && pair[1].is_number_integer()) {
                    into[pair[0].get<std::int64_t>()] += sign * pair[1].get<std::int64_t>();
                }
            }
        }
        return sign * (fine.contains("open") && fine["open"].is_number_integer() ? fine["open"].get<std::int64_t>() : 0);
    };
    std::map<std::int64_t, std::int64_t> counts;
    const std::int64_t open = read(after, counts, 1) + read(before, counts, -1);
    s.max_us = counter(after, max_at);
    std::vector<std::pair<std::int64_t, std::int64_t>> run;
    for (const auto& [le, n] : counts) {
        if (n > 0) {
            run.emplace_back(le, n);
            s.steps += n;
        }
    }
    s.steps += std::max<std::int64_t>(open, 0);
    const auto q = [&](double p) {
        return std::min(session::LatenessHistogram::quantile_us(run, std::max<std::int64_t>(open, 0), s.max_us, p),
                        s.max_us);
    };
    s.p50_us = q(0.50);
    s.p99_us = q(0.99);
    s.p999_us = q(0.999);
    return s;
}

} // namespace clicker::simulate
