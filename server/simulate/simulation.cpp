#include "server/simulate/simulation.hpp"

#include "server/api/participant_routes.hpp"
#include "server/flow/flow_engine.hpp"
#include "server/language/language_gateway.hpp"
#include "server/net/server_context.hpp"
#include "server/phases/kinds.hpp"
#include "server/practice/practice_routes.hpp"
#include "server/session/virtual_scheduler.hpp"
#include "server/session/virtual_writes.hpp"
#include "server/simulate/in_process_transport.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/study/seeds.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include <SQLiteCpp/Database.h>

#include <chrono>
#include <random>
#include <stdexcept>

namespace clicker::simulate {

namespace {

// Virtual time starts at a fixed date, so the same seed writes the same timestamps.
constexpr std::int64_t virtual_epoch_us = 1'767'225'600'000'000; // 2026-01-01T00:00:00Z
constexpr std::size_t write_queue_capacity = 1'000'000;

} // namespace

study::Study load_simulated_study(const SimulationConfig& config)
{
    study::StudyLoad loaded = study::load_study(config.study_dir, phases::standard_catalog());
    if (!loaded.study) {
        throw std::runtime_error("the study in " + config.study_dir.string() + " is not valid:\n" +
                                 study::format_errors(loaded.errors));
    }
    if (!config.trainers.population && config.trainers.strategies.empty()) {
        throw std::runtime_error("the simulated trainers need at least one strategy");
    }
    try {
        effective_population(config.trainers).validate();
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(std::string("the simulated trainers: ") + e.what());
    }
    return std::move(*loaded.study);
}

SimulationResult run_simulation(const SimulationConfig& config, const std::function<void(int, int)>& progress)
{
    const auto wall_start = std::chrono::steady_clock::now();
    net::ServerContext ctx;
    ctx.db_file = config.db_file;
    ctx.study = load_simulated_study(config);
    const session::SteadyTime start = session::SteadyTime{} + std::chrono::hours(1);
    auto scheduler = std::make_shared<session::VirtualScheduler>(start, virtual_epoch_us);
    // The writer thread works beside the scheduler, in one long transaction;
    // what the flow waits for comes back in order (session/virtual_writes.hpp).
    // Small batches, so a completion the flow waits for is not stuck behind
    // thousands of rows; rare commits, because the flow waits through each
    // (400 need-for-speed participants: 19.1 s at 4,096 jobs a commit, 15.2 s at 65,536).
    storage::Writer writer(config.db_file, write_queue_capacity, 64, storage::Writer::Commit::long_transaction, 65536);
    session::route_to_virtual_time(writer, *scheduler);
    ctx.writer = &writer;
    // The server's own draws (ids, tokens, participant seeds) come from the
    // run's seed too, so one seed writes the same rows every time.
    auth::IdSource ids(study::derive_seed(config.seed, "server ids"));
    flow::FlowEngine engine(ctx.study, writer, [scheduler] { return scheduler->wall_now_us(); });
    engine.use_ids(ids);
    // As in clicker serve: language-prior blocks are resolved on their way to the session.
    language::LanguageGateway language(engine, ctx.study.resources, writer,
                                       [scheduler] { return scheduler->wall_now_us(); });
    {
        const auto db = storage::open_database(config.db_file, storage::Access::read_only);
        engine.restore(*db);
        language.restore(*db);
    }
    engine.on_participant_done([&language](const std::string& id) { language.forget(id); });
    ctx.training_gateway = &language;
    ctx.sessions = std::make_unique<session::SessionHost>(
        session::SessionHost::Services{&writer, &language, &ctx.study.resources, &ids,
                                       session::SessionStore::Mode::direct},
        [scheduler] { return scheduler; });
    api::add_participant_routes(ctx.routes, engine, ctx.study, ctx.path_prefix);
    // As clicker serve does: the practice phases behind the study engine itself.
    practice::add_practice_routes(ctx.routes, engine, writer, ctx.study, [scheduler] { return scheduler->wall_now_us(); });
    JudgeCache judges(ctx.sessions->plans(), ctx.study.resources);
    const InProcessApi api(ctx.routes);
    InProcessTransport transport(api, ctx);

    Services services{&transport, scheduler, &judges, &config.trainers, ctx.study.phase_kinds};
    SimulationResult result;
    result.participants.resize(static_cast<std::size_t>(config.participants));
    int finished = 0;
    session::SteadyTime last_end = start;
    std::vector<std::shared_ptr<SimulatedParticipant>> people;
    std::vector<std::unique_ptr<session::Timer>> arrivals;
    std::mt19937_64 rng(config.seed);
    // Built by appending: "S" + std::to_string(...) trips GCC 12's -Wstringop-overflow.
    std::string id_prefix = "S";
    id_prefix += std::to_string(config.seed);
    std::exponential_distribution<double> gap(config.trainers.arrival_seconds > 0 ? 1.0 / config.trainers.arrival_seconds
                                                                                   : 1.0);
    double arrival_s = 0.0;
    for (int i = 0; i < config.participants; ++i) {
        const std::uint64_t seed = rng();
        // A per-run prefix keeps the Prolific ids of two runs into one database apart.
        auto person = std::make_shared<SimulatedParticipant>(
            services, i, seed, [&, i](ParticipantRecord r) {
                result.participants[static_cast<std::size_t>(i)] = std::move(r);
                last_end = std::max(last_end, scheduler->now());
                ++finished;
                if (progress) {
                    progress(finished, config.participants);
                }
            },
            id_prefix);
        people.push_back(person);
        auto timer = scheduler->make_timer();
        timer->wait_until(start + std::chrono::microseconds(static_cast<std::int64_t>(arrival_s * 1e6)),
                          [person] { person->start(); });
        arrivals.push_back(std::move(timer));
        if (config.trainers.arrival_seconds > 0) {
            arrival_s += gap(rng);
        }
    }
    // Every participant ends (the trainers' patience bounds each block); the
    // cap only guards against a study the simulated trainers cannot finish.
    const auto cap = start + std::chrono::seconds(static_cast<std::int64_t>(arrival_s)) + std::chrono::hours(48);
    scheduler->run(cap);
    result.cell_fill = engine.cell_fill();
    writer.stop();
    result.write_jobs = writer.stats().committed_jobs;
    result.transactions = writer.stats().transactions;
    if (writer.stats().failed_jobs > 0 || !writer.healthy()) {
        result.problems.push_back(std::to_string(writer.stats().failed_jobs) + " writes failed" +
                                  (writer.healthy() ? "" : " (the database is unhealthy)"));
    }

    for (const auto& r : result.participants) {
        ++result.statuses[r.status.empty() ? "(none)" : r.status];
        result.steps += r.totals.steps;
        result.presses += r.totals.presses;
        result.acknowledged += r.totals.acks;
        result.suggestions += r.totals.suggestions;
        result.practice_inputs += r.practice_inputs;
        if (result.protocol_errors == 0 && r.totals.errors > 0) {
            result.first_protocol_error = r.totals.first_error;
        }
        result.protocol_errors += r.totals.errors;
        if (!r.problem.empty()) {
            result.problems.push_back("participant " + std::to_string(r.number) + ": " + r.problem);
        }
    }
    if (finished < config.participants) {
        result.problems.push_back(std::to_string(config.participants - finished) +
                                  " participants had not finished after 48 virtual hours");
    }
    result.virtual_seconds = std::chrono::duration<double>(last_end - start).count();
    arrivals.clear();
    people.clear();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
}

} // namespace clicker::simulate
