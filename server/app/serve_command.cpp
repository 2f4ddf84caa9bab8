// clicker serve: run the study server until SIGINT or SIGTERM.
#include "server/app/commands.hpp"
#include "server/app/resource_paths.hpp"
#include "server/api/participant_routes.hpp"
#include "server/flow/flow_engine.hpp"
#include "server/language/language_gateway.hpp"
#include "server/http/router.hpp"
#include "server/http/study_files.hpp"
#include "server/net/health.hpp"
#include "server/net/listener.hpp"
#include "server/net/server_context.hpp"
#include "server/phases/kinds.hpp"
#include "server/practice/practice_routes.hpp"
#include "server/researcher/researcher_area.hpp"
#include "server/researcher/researcher_routes.hpp"
#include "server/session/asio_scheduler.hpp"
#include "server/session/session_host.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"

#include <SQLiteCpp/Database.h>
#include <spdlog/spdlog.h>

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
    if (!root && (!args.has("web") || !args.has("study"))) {
        std::cerr << "clicker serve: cannot find web/ and studies/; set CLICKER_HOME or pass --web and --study\n";
        return 2;
    }
    const std::filesystem::path web = args.has("web") ? std::filesystem::path(*args.get("web")) : *root / "web";
    const std::filesystem::path study_dir =
        args.has("study") ? std::filesystem::path(*args.get("study")) : *root / "studies" / "need-for-speed";
    const std::filesystem::path db_file = args.get_or("db", "data/clicker.sqlite");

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

    // Declared before the context: the training sessions it holds own timers
    // and sockets of this io_context, so they must go first. (The other way
    // round, a session still in its reconnect grace period at shutdown
    // cancelled its timers on a destroyed reactor, and the server hung on
    // SIGTERM.)
    net::asio::io_context ioc(*threads);
    net::ServerContext context;
    context.web_root = web_root;
    context.db_file = db_file;
    context.study = std::move(*loaded.study);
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
            std::error_code ec;
            if (std::filesystem::exists(file, ec)) {
                return "database or disk is full (test fault: " + file.string() + " exists)";
            }
            return std::nullopt;
        });
        spdlog::warn("testing only: writes fail while {} exists", *fault_file);
    }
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
    api::add_participant_routes(context.routes, *flow_engine, context.study);
    practice::add_practice_routes(context.routes, *flow_engine, *writer, context.study);
    net::add_health_route(context.routes, context);
    web::add_study_file_routes(context.routes, context.study.folder);
    const auto researcher_area = researcher::add_researcher_routes(
        context.routes, {context.db_file, context.web_root, &context.study, context.writer});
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
    listener->run();

    const auto bound = listener->local_endpoint();
    const std::string host = bound.address().is_v6() ? "[" + bound.address().to_string() + "]" : bound.address().to_string();
    const std::string base = "http://" + host + ":" + std::to_string(bound.port());
    std::cout << "clicker " << CLICKER_VERSION << " serving study '" << context.study.name << "'\n"
              << "  participant URL: " << base << "/\n"
              << "  researcher URL:  " << base << "/researcher/\n"
              << "  health:          " << base << "/healthz\n"
              << "  database:        " << std::filesystem::absolute(db_file).string() << "\n"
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
                {"test-write-fault", "FILE", "testing only: every write fails while FILE exists, as on a full disk"},
            },
            {},
            {}},
        serve};
}

} // namespace clicker::app
