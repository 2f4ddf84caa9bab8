// clicker serve: run the study server until SIGINT or SIGTERM.
#include "server/app/commands.hpp"
#include "server/app/resource_paths.hpp"
#include "server/api/participant_routes.hpp"
#include "server/flow/flow_engine.hpp"
#include "server/language/language_gateway.hpp"
#include "server/http/router.hpp"
#include "server/monitoring/metrics_listener.hpp"
#include "server/monitoring/server_metrics.hpp"
#include "server/net/listener.hpp"
#include "server/net/server_context.hpp"
#include "server/practice/practice_routes.hpp"
#include "server/researcher/researcher_area.hpp"
#include "server/researcher/researcher_routes.hpp"
#include "server/storage/database.hpp"
#include "server/storage/database_lock.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include <SQLiteCpp/Database.h>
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

// "/s/study" -> "/s/study/"; nullopt unless an absolute path of URL-safe
// characters (it goes into Set-Cookie's Path).
std::optional<std::string> parse_path_prefix(const std::string& text)
{
    if (text.empty() || text.front() != '/' || text.find("//") != std::string::npos ||
        text.find("/../") != std::string::npos ||
        text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-._~/") !=
            std::string::npos) {
        return std::nullopt;
    }
    return text.back() == '/' ? text : text + "/";
}

std::string url_of(const net::tcp::endpoint& bound)
{
    const std::string host =
        bound.address().is_v6() ? "[" + bound.address().to_string() + "]" : bound.address().to_string();
    return "http://" + host + ":" + std::to_string(bound.port());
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

    study::StudyLoad loaded = study::load_study(study_dir);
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

    // Declared before the context: the training sessions it holds own timers
    // and sockets of this io_context, so they must go first. (The other way
    // round, a session still in its reconnect grace period at shutdown
    // cancelled its timers on a destroyed reactor, and the server hung on
    // SIGTERM.)
    net::asio::io_context ioc(*threads);
    net::ServerContext context;
    context.web_root = web_root;
    context.db_file = db_file;
    context.path_prefix = *path_prefix;
    context.study = std::move(*loaded.study);
    std::unique_ptr<storage::Writer> writer;
    try {
        writer = std::make_unique<storage::Writer>(db_file, write_queue_capacity);
    } catch (const std::exception& e) {
        std::cerr << "clicker serve: " << e.what() << "\n";
        return 1;
    }
    context.writer = writer.get();
    // The participants' flow state, rebuilt from the database before serving.
    auto flow_engine = std::make_unique<flow::FlowEngine>(context.study, *writer);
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
    context.training_gateway = language_gateway.get();
    api::add_participant_routes(context.routes, *flow_engine);
    practice::add_practice_routes(context.routes, *flow_engine, *writer, context.study);
    web::add_core_routes(context.routes);
    const auto researcher_area = researcher::add_researcher_routes(context);

    context.session_executor = ioc.get_executor(); // training sessions make their strands on it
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
              << "listening on " << base << "/" << std::endl;

    net::asio::signal_set signals(ioc, SIGINT, SIGTERM);
    signals.async_wait([&](net::error_code, int) {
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
    writer->stop();
    const auto stats = writer->stats();
    std::cout << "stopped; " << stats.committed_jobs << " writes committed, " << stats.failed_jobs << " failed\n";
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
            },
            {},
            {}},
        serve};
}

} // namespace clicker::app
