// clicker serve: run the study server until SIGINT or SIGTERM.
#include "server/app/commands.hpp"
#include "server/app/resource_paths.hpp"
#include "server/api/participant_routes.hpp"
#include "server/flow/flow_engine.hpp"
#include "server/language/language_gateway.hpp"
#include "server/http/router.hpp"
#include "server/http/study_files.hpp"
#include "server/monitoring/metrics_listener.hpp"
#include "server/monitoring/server_metrics.hpp"
#include "server/net/health.hpp"
#include "server/net/listener.hpp"
#include "server/net/open_files.hpp"
#include "server/net/server_context.hpp"
#include "server/phases/kinds.hpp"
#include "server/practice/practice_routes.hpp"
#include "server/researcher/researcher_area.hpp"
#include "server/researcher/researcher_routes.hpp"
#include "server/session/asio_scheduler.hpp"
#include "server/session/session_host.hpp"
#include "server/storage/database.hpp"
#include "server/storage/database_lock.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include <SQLiteCpp/Database.h>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <charconv>
#include <iostream>
#include <thread>
#include <vector>

namespace clicker::app {

namespace {

constexpr std::size_t write_queue_capacity = 100000;

struct ListenAddress {
    std::string host;
    unsigned short port = 0;
};

std::optional<ListenAddress> parse_listen(const std::string& text)
{
    const auto colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0) {
        return std::nullopt;
    }
    ListenAddress a;
    a.host = text.substr(0, colon);
    if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') {
        a.host = a.host.substr(1, a.host.size() - 2);
    }
    const std::string port = text.substr(colon + 1);
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (ec != std::errc{} || end != port.data() + port.size() || value > 65535) {
        return std::nullopt;
    }
    a.port = static_cast<unsigned short>(value);
    return a;
}

std::optional<int> parse_threads(const std::string& text)
{
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || value < 1 || value > 64) {
        return std::nullopt;
    }
    return value;
}

std::optional<std::size_t> parse_count(const std::string& text, std::size_t max)
{
    std::size_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || value < 1 || value > max) {
        return std::nullopt;
    }
    return value;
}

// The connection caps: from the open-file limit (raised to the hard limit
// first), or the operator's --max-connections; nullopt after printing why
// an option is wrong.
std::optional<net::ConnectionPolicy> connection_policy(const cli::ParsedArgs& args, const net::DescriptorBudget& budget)
{
    net::ConnectionPolicy policy;
    policy.max_connections = budget.max_connections;
    if (const auto text = args.get("max-connections")) {
        const auto n = parse_count(*text, 1'000'000);
        if (!n) {
            std::cerr << "clicker serve: --max-connections must be a whole number from 1 to 1000000\n";
            return std::nullopt;
        }
        if (*n > budget.max_connections) {
            std::cerr << "clicker serve: warning: --max-connections " << *n << " is more than the open-file limit "
                      << budget.open_files << " leaves for connections (" << budget.max_connections
                      << "); when descriptors run out, new connections wait\n";
        }
        policy.max_connections = *n;
    }
    if (const auto text = args.get("connections-per-address")) {
        const auto n = parse_count(*text, 1'000'000);
        if (!n) {
            std::cerr << "clicker serve: --connections-per-address must be a whole number from 1 to 1000000\n";
            return std::nullopt;
        }
        policy.per_address = *n;
    }
    const auto proxies = args.all("trusted-proxy");
    for (const auto& text : proxies.empty() ? std::vector<std::string>{"127.0.0.1", "::1"} : proxies) {
        net::error_code ec;
        const auto address = net::asio::ip::make_address(text, ec);
        if (ec) {
            std::cerr << "clicker serve: --trusted-proxy must be an IP address, e.g. 127.0.0.1 (got '" << text << "')\n";
            return std::nullopt;
        }
        policy.trusted_proxies.push_back(address);
    }
    return policy;
}

// How many new participants one address may create, and how many may wait
// before consenting (flow/start_limiter.hpp); nullopt after printing why an
// option is wrong.
std::optional<flow::FlowLimits> flow_limits(const cli::ParsedArgs& args)
{
    flow::FlowLimits limits;
    if (const auto text = args.get("starts-per-address")) {
        const auto n = parse_count(*text, 1'000'000);
        if (!n) {
            std::cerr << "clicker serve: --starts-per-address must be a whole number from 1 to 1000000\n";
            return std::nullopt;
        }
        limits.starts.burst = static_cast<double>(*n);
    }
    if (const auto text = args.get("start-refill-ms")) {
        const auto n = parse_count(*text, 86'400'000);
        if (!n) {
            std::cerr << "clicker serve: --start-refill-ms must be a whole number of milliseconds from 1 to 86400000\n";
            return std::nullopt;
        }
        limits.starts.refill_us = static_cast<std::int64_t>(*n) * 1000;
    }
    if (const auto text = args.get("max-unconsented")) {
        const auto n = parse_count(*text, 10'000'000);
        if (!n) {
            std::cerr << "clicker serve: --max-unconsented must be a whole number from 1 to 10000000\n";
            return std::nullopt;
        }
        limits.max_unconsented = *n;
    }
    return limits;
}

// "/s/study" -> "/s/study/"; nullopt unless an absolute path of URL-safe
// characters (it goes into Set-Cookie's Path) whose segments are names: an
// empty, "." or ".." segment would make the browser's URL and ours differ.
std::optional<std::string> parse_path_prefix(const std::string& text)
{
    if (text.empty() || text.front() != '/' ||
        text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-._~/") !=
            std::string::npos) {
        return std::nullopt;
    }
    std::string out = text.back() == '/' ? text : text + "/";
    for (std::size_t at = 1; at < out.size();) {
        const std::size_t end = out.find('/', at);
        const std::string_view segment(out.data() + at, end - at);
        if (segment.empty() || segment == "." || segment == "..") {
            return std::nullopt;
        }
        at = end + 1;
    }
    return out;
}

std::string url_of(const net::tcp::endpoint& bound)
{
    // Appended piece by piece: "[" + address trips GCC 12's -Wstringop-overflow.
    std::string url = "http://";
    const bool v6 = bound.address().is_v6();
    url += v6 ? "[" : "";
    url += bound.address().to_string();
    url += v6 ? "]:" : ":";
    url += std::to_string(bound.port());
    return url;
}

int serve(const cli::ParsedArgs& args)
{
    const auto root = find_resource_root();
    const auto listen = parse_listen(args.get_or("listen", "127.0.0.1:8080"));
    if (!listen) {
        std::cerr << "clicker serve: --listen must be HOST:PORT, e.g. 127.0.0.1:8080\n";
        return 2;
    }
    const auto threads = parse_threads(args.get_or("threads", "2"));
    if (!threads) {
        std::cerr << "clicker serve: --threads must be a whole number from 1 to 64\n";
        return 2;
    }
    const auto metrics_listen =
        args.has("metrics-listen") ? parse_listen(*args.get("metrics-listen")) : std::optional<ListenAddress>();
    if (args.has("metrics-listen") && !metrics_listen) {
        std::cerr << "clicker serve: --metrics-listen must be HOST:PORT, e.g. 127.0.0.1:9100\n";
        return 2;
    }
    const auto path_prefix = parse_path_prefix(args.get_or("path-prefix", "/"));
    if (!path_prefix) {
        std::cerr
            << "clicker serve: --path-prefix must be a path such as /s/need-for-speed/ (letters, digits, - . _ ~ /)\n";
        return 2;
    }
    if (!root && (!args.has("web") || !args.has("study"))) {
        std::cerr << "clicker serve: cannot find web/ and studies/; set CLICKER_HOME or pass --web and --study\n";
        return 2;
    }
    const std::filesystem::path web = args.has("web") ? std::filesystem::path(*args.get("web")) : *root / "web";
    const std::filesystem::path study_dir =
        args.has("study") ? std::filesystem::path(*args.get("study")) : *root / "studies" / "need-for-speed";
    const std::filesystem::path db_file = args.get_or("db", "data/clicker.sqlite");
    // Before anything opens a file: the connection cap follows the open-file limit.
    const net::DescriptorBudget descriptors = net::raise_open_file_limit();
    const auto policy = connection_policy(args, descriptors);
    const auto limits = flow_limits(args);
    if (!policy || !limits) {
        return 2;
    }

    study::StudyLoad loaded = study::load_study(study_dir, phases::standard_catalog());
    if (!loaded.study) {
        std::cerr << "clicker serve: the study in " << study_dir.string() << " is not valid:\n";
        for (const auto& e : loaded.errors) {
            std::cerr << "  " << (e.path.empty() ? "/" : e.path) << ": " << e.message << "\n";
        }
        return 2;
    }
    std::error_code ec;
    const auto web_root = std::filesystem::canonical(web, ec);
    if (ec || !std::filesystem::is_regular_file(web_root / "index.html")) {
        std::cerr << "clicker serve: " << web.string() << " holds no index.html\n";
        return 2;
    }

    // Refuse now, in one line, what would otherwise fail at the first
    // participant's answer ("could not save") or corrupt the flow state.
    if (const std::string problem = storage::write_access_problem(db_file); !problem.empty()) {
        std::cerr << "clicker serve: cannot serve " << db_file.string() << ": " << problem << "\n";
        return 1;
    }
    std::string lock_problem;
    auto lock = storage::DatabaseLock::acquire(db_file,
                                               "pid " + std::to_string(::getpid()) + ", clicker serve --listen " +
                                                   args.get_or("listen", "127.0.0.1:8080"),
                                               lock_problem);
    if (!lock) {
        std::cerr << "clicker serve: " << lock_problem << "\n";
        return 1;
    }

    // Declared before the context, and after a run never destroyed: its
    // abandoned handlers own connections and training sessions that point
    // into the context (the connection table, the host's counters), so
    // destroying it after the context writes into freed memory, and
    // destroying it first leaves the sessions' timers on a destroyed reactor
    // (that hung SIGTERM once). The process exits right after.
    auto ioc_storage = std::make_unique<net::asio::io_context>(*threads);
    net::asio::io_context& ioc = *ioc_storage;
    net::ServerContext context;
    context.web_root = web_root;
    context.db_file = db_file;
    context.path_prefix = *path_prefix;
    context.study = std::move(*loaded.study);
    context.connections.configure(*policy);
    std::unique_ptr<storage::Writer> writer;
    try {
        writer = std::make_unique<storage::Writer>(db_file, write_queue_capacity);
    } catch (const std::exception& e) {
        std::cerr << "clicker serve: " << e.what() << "\n";
        return 1;
    }
    context.writer = writer.get();
    if (const auto fault_file = args.get("test-write-fault")) {
        // The fault tests' stand-in for a full disk where no small file
        // system can be mounted: while the file exists, every write fails.
        writer->inject_faults([file = std::filesystem::path(*fault_file)]() -> std::optional<std::string> {
            std::error_code exists_ec;
            if (std::filesystem::exists(file, exists_ec)) {
                return "database or disk is full (test fault: " + file.string() + " exists)";
            }
            return std::nullopt;
        });
        spdlog::warn("testing only: writes fail while {} exists", *fault_file);
    }
    // The participants' flow state, rebuilt from the database before serving.
    auto flow_engine = std::make_unique<flow::FlowEngine>(context.study, *writer, flow::FlowEngine::Clock{}, *limits);
    // Blocks whose task prior is a dog's language model are resolved on their way to the session.
    auto language_gateway =
        std::make_unique<language::LanguageGateway>(*flow_engine, context.study.resources, *writer);
    try {
        const auto db = storage::open_database(db_file, storage::Access::read_only);
        flow_engine->restore(*db);
        language_gateway->restore(*db);
    } catch (const std::exception& e) {
        std::cerr << "clicker serve: cannot read the participants from " << db_file.string() << ": " << e.what() << "\n";
        return 1;
    }
    // Language priors and learning (milliseconds each) run here, not on the
    // I/O threads; one thread, as they share one lock. Joined before the
    // writer stops, so a block's model and outcome are still submitted.
    auto language_pool = std::make_unique<net::asio::thread_pool>(1);
    const auto offload = [pool = language_pool.get()](std::function<void()> work) {
        net::asio::post(*pool, std::move(work));
    };
    language_gateway->offload_to(offload);
    // A participant's dogs are forgotten in the same queue: after any of
    // their learning waiting there, and without taking the dogs' lock under
    // the flow engine's (this is called with it held).
    flow_engine->on_participant_done([offload, gateway = language_gateway.get()](const std::string& id) {
        offload([gateway, id] { gateway->forget(id); });
    });
    context.training_gateway = language_gateway.get();
    api::add_participant_routes(context.routes, *flow_engine, context.study, context.path_prefix);
    practice::add_practice_routes(context.routes, *flow_engine, *writer, context.study);
    net::add_health_route(context.routes, context);
    web::add_study_file_routes(context.routes, context.study.folder);
    // Withdrawal ends the participant's live sessions (on the host, made
    // below, before any request) and then deletes their rows.
    researcher::ParticipantRights rights;
    rights.withdraw = [engine = flow_engine.get(), &context, offload](withdrawal::WithdrawalRequest request,
                                                                      std::string by,
                                                                      researcher::ParticipantRights::Answer answer) {
        engine->withdraw(
            std::move(request), std::move(by),
            [&context, offload](const std::string& id, std::function<void()> then) {
                // The delete is queued after the language work already waiting
                // (a block that ended just before may still be learning, and
                // would store its model after the delete otherwise).
                context.sessions->withdraw(id, [offload, then = std::move(then)]() mutable { offload(std::move(then)); });
            },
            [answer = std::move(answer)](flow::Reply reply) { answer(reply.status, std::move(reply.body)); });
    };
    rights.unlink_ids = [engine = flow_engine.get()](withdrawal::UnlinkRequest request,
                                                     researcher::ParticipantRights::Answer answer) {
        engine->unlink_ids(std::move(request),
                           [answer = std::move(answer)](flow::Reply reply) { answer(reply.status, std::move(reply.body)); });
    };
    const auto researcher_area = researcher::add_researcher_routes(
        context.routes, {context.db_file, context.web_root, &context.study, context.writer,
                         [&context] { return net::health_report(context); }, context.path_prefix, std::move(rights),
                         [engine = flow_engine.get()](int cell, flow::ReplyFn reply) {
                             engine->start_preview(cell, std::move(reply));
                         }});
    context.routes.set_fallback(web::static_site(context.web_root, context.study.recruitment.mturk));

    // Each training session runs on its own strand of the io_context.
    context.sessions = std::make_unique<session::SessionHost>(
        session::SessionHost::Services{writer.get(), language_gateway.get(), &context.study.resources, nullptr},
        [executor = ioc.get_executor()] { return std::make_shared<session::AsioScheduler>(executor); });
    std::shared_ptr<net::Listener> listener;
    try {
        const auto address = net::asio::ip::make_address(listen->host);
        listener = std::make_shared<net::Listener>(ioc, net::tcp::endpoint(address, listen->port), context);
    } catch (const std::exception& e) {
        std::cerr << "clicker serve: cannot listen on " << args.get_or("listen", "127.0.0.1:8080") << ": " << e.what()
                  << "\n";
        return 1;
    }
    std::shared_ptr<monitoring::MetricsListener> metrics;
    if (metrics_listen) {
        try {
            metrics = std::make_shared<monitoring::MetricsListener>(
                ioc, net::tcp::endpoint(net::asio::ip::make_address(metrics_listen->host), metrics_listen->port),
                [&context] { return monitoring::server_metrics(context); });
        } catch (const std::exception& e) {
            std::cerr << "clicker serve: cannot listen on " << *args.get("metrics-listen")
                      << " for /metrics: " << e.what() << "\n";
            return 1;
        }
        metrics->run();
    }
    listener->run();

    const std::string base = url_of(listener->local_endpoint());
    // The address bound (with --listen ...:0 the port is only known now):
    // clicker admin finds the server here to withdraw through it.
    (void)lock->rewrite_holder("pid " + std::to_string(::getpid()) + ", clicker serve --listen " +
                               base.substr(std::string("http://").size()));
    std::cout << "clicker " << CLICKER_VERSION << " serving study '" << context.study.name << "'\n"
              << "  participant URL: " << base << "/\n"
              << "  researcher URL:  " << base << "/researcher/\n"
              << "  health:          " << base << "/healthz\n";
    if (metrics) {
        std::cout << "  metrics:         " << url_of(metrics->local_endpoint()) << "/metrics\n";
    }
    if (context.path_prefix != "/") {
        std::cout << "  path prefix:     " << context.path_prefix << " (what browsers see before these paths)\n";
    }
    std::cout << "  database:        " << std::filesystem::absolute(db_file).string() << "\n"
              << "  connections:     at most " << policy->max_connections << ", " << policy->per_address
              << " per client address (open-file limit " << descriptors.open_files
              << (descriptors.open_files > descriptors.soft_before
                      ? ", raised from " + std::to_string(descriptors.soft_before)
                      : std::string())
              << ")\n"
              << "listening on " << base << "/" << std::endl;

    auto signals = std::make_unique<net::asio::signal_set>(ioc, SIGINT, SIGTERM);
    signals->async_wait([&](net::error_code, int) {
        spdlog::info("stopping: finishing pending writes");
        ioc.stop();
    });

    std::vector<std::thread> pool;
    for (int i = 1; i < *threads; ++i) {
        pool.emplace_back([&ioc] { ioc.run(); });
    }
    ioc.run();
    for (auto& t : pool) {
        t.join();
    }
    researcher::stop_researcher_area(*researcher_area);
    language_pool->join();
    writer->stop();
    const auto stats = writer->stats();
    std::cout << "stopped; " << stats.committed_jobs << " writes committed, " << stats.failed_jobs << " failed\n";
    static net::asio::io_context* const kept_until_exit = ioc_storage.release();
    (void)kept_until_exit;
    return 0;
}

} // namespace

Command serve_command()
{
    return Command{
        cli::CommandSpec{
            "serve",
            "Run the study server: the participant pages, the WebSocket sessions and the database writer.",
            {
                {"study", "DIR", "the study folder (default: studies/need-for-speed)"},
                {"db", "FILE", "the SQLite file, created if missing (default: data/clicker.sqlite)"},
                {"listen", "HOST:PORT", "the address to listen on; port 0 picks a free port (default: 127.0.0.1:8080)"},
                {"web", "DIR", "the static front end (default: the shipped web/)"},
                {"threads", "N", "I/O threads (default: 2)"},
                {"metrics-listen", "HOST:PORT",
                 "serve GET /metrics (Prometheus text) on this separate address, e.g. 127.0.0.1:9100 (default: off)"},
                {"path-prefix", "PATH",
                 "the path browsers see in front of this server's paths when a proxy strips it, e.g. "
                 "/s/need-for-speed/ (scopes the cookies; default: /)"},
                {"max-connections", "N",
                 "open connections at most (default: what the open-file limit leaves, which serve raises to the hard "
                 "limit first)"},
                {"connections-per-address", "N", "open connections of one client address at most (default: 64)"},
                {"starts-per-address", "N",
                 "new participants one client address may create at once, then one per --start-refill-ms (default: 30)"},
                {"start-refill-ms", "MS", "how often a client address may create one more participant (default: 10000)"},
                {"max-unconsented", "N", "participants held at once who have not consented yet (default: 20000)"},
                {"trusted-proxy", "ADDRESS",
                 "a reverse proxy whose clients all arrive from its address, so the per-address cap does not apply "
                 "to it; repeat for several (default: 127.0.0.1 and ::1)",
                 true},
                {"test-write-fault", "FILE", "testing only: every write fails while FILE exists, as on a full disk"},
            },
            {},
            {}},
        serve};
}

} // namespace clicker::app
