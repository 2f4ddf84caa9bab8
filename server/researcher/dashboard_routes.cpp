#include "server/researcher/dashboard_routes.hpp"

#include "server/export/export_file.hpp"
#include "server/export/study_export.hpp"
#include "server/http/responses.hpp"
#include "server/researcher/dashboard_query.hpp"
#include "server/researcher/export_download.hpp"
#include "server/researcher/participant_list.hpp"
#include "server/researcher/plot_data.hpp"
#include "server/researcher/request_auth.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Transaction.h>

#include <algorithm>

namespace clicker::researcher {

namespace http = boost::beast::http;

namespace {

constexpr std::string_view jobs_prefix = "/api/researcher/export-jobs/";

void dashboard(const Area& area, RequestPtr req, const auth::SignInSession&, web::Respond respond)
{
    on_pool(area, req, respond, [area, req, respond] {
        auto db = storage::open_database(area->db_file, storage::Access::read_only);
        respond(json_answer(*req, http::status::ok, dashboard_snapshot(*db, *area->study, now_us())));
    });
}

nlohmann::json compute_plots(ResearcherArea& area, const std::string& study)
{
    auto db = storage::open_database(area.db_file, storage::Access::read_only);
    SQLite::Transaction snapshot(*db, SQLite::TransactionBehavior::DEFERRED);
    const exporting::ExportFile* blocks = exporting::find_export_file("blocks.csv");
    // Only the served study's design says which plots apply; each part is
    // read only when a plot needs it.
    const std::vector<std::string> kinds =
        study == area.study->name ? plot_kinds(*area.study) : std::vector<std::string>{};
    const auto wants = [&kinds](const char* kind) { return std::find(kinds.begin(), kinds.end(), kind) != kinds.end(); };
    nlohmann::json out{{"study", study},
                       {"kinds", kinds},
                       {"blocks", nullptr},
                       {"likert", wants("likert") ? likert_distributions(*db, *area.study, study) : nlohmann::json::array()},
                       {"switches", wants("strategy") ? strategy_switches(*db, study) : nlohmann::json::array()},
                       {"assignment", wants("assignment") ? assignment_counts(*db, study) : nlohmann::json::array()}};
    if (blocks != nullptr && (wants("speed") || wants("strategy"))) {
        out["blocks"] = export_table(*db, *blocks, export_options(area, study));
    }
    return out;
}

struct ComputingFlag {
    ResearcherArea& area;
    std::string study;
    ComputingFlag(ResearcherArea& a, std::string s) : area(a), study(std::move(s)) {}
    ComputingFlag(const ComputingFlag&) = delete;
    ComputingFlag& operator=(const ComputingFlag&) = delete;
    ~ComputingFlag()
    {
        std::lock_guard lock(area.plots.mutex);
        area.plots.computing.erase(study);
    }
};

void plots(const Area& area, RequestPtr req, const auth::SignInSession&, web::Respond respond)
{
    bool malformed = false;
    const auto asked = query_param(req->target(), "study", malformed);
    if (malformed) {
        respond(error_answer(*req, http::status::bad_request, "malformed study name"));
        return;
    }
    const std::string study = asked.value_or(area->study->name);
    on_pool(area, req, respond, [area, req, respond, study] {
        const std::int64_t now = now_us();
        {
            std::lock_guard lock(area->plots.mutex);
            const auto it = area->plots.by_study.find(study);
            const bool fresh = it != area->plots.by_study.end() &&
                               now - it->second.first < std::max(plot_cache_us, plot_recompute_factor * it->second.second.value("compute_us", std::int64_t{0}));
            const bool busy = it != area->plots.by_study.end() && area->plots.computing.count(study) > 0;
            if (fresh || busy) {
                respond(json_answer(*req, http::status::ok, it->second.second));
                return;
            }
            area->plots.computing.insert(study);
        }
        const ComputingFlag flag{*area, study}; // cleared however the computation ends
        nlohmann::json data = compute_plots(*area, study);
        data["computed_us"] = now;
        data["compute_us"] = now_us() - now;
        {
            std::lock_guard lock(area->plots.mutex);
            area->plots.by_study[study] = {now, data};
        }
        respond(json_answer(*req, http::status::ok, data));
    });
}

void participants(const Area& area, RequestPtr req, const auth::SignInSession&, web::Respond respond)
{
    bool malformed = false;
    const auto study = query_param(req->target(), "study", malformed);
    const auto status = query_param(req->target(), "status", malformed);
    if (malformed || (status && status->size() > 32)) {
        respond(error_answer(*req, http::status::bad_request, "malformed study or status"));
        return;
    }
    on_pool(area, req, respond, [area, req, respond, study = study.value_or(area->study->name), status = status.value_or("")] {
        auto db = storage::open_database(area->db_file, storage::Access::read_only);
        respond(json_answer(*req, http::status::ok, participant_list(*db, study, status, now_us())));
    });
}

void list_exports(const Area&, RequestPtr req, const auth::SignInSession&, web::Respond respond)
{
    nlohmann::json files = nlohmann::json::array();
    for (const auto& f : exporting::export_files()) {
        files.push_back({{"name", f.name}, {"description", f.description}});
    }
    respond(json_answer(*req, http::status::ok, {{"files", files}}));
}

void start_job(const Area& area, RequestPtr req, const auth::SignInSession& session, web::Respond respond)
{
    const auto body = nlohmann::json::parse(req->body(), nullptr, false);
    if (!body.is_object() || !body.contains("file") || !body["file"].is_string() ||
        (body.contains("study") && !body["study"].is_string() && !body["study"].is_null())) {
        respond(error_answer(*req, http::status::bad_request, "send JSON {\"file\": NAME, \"study\": NAME or null}"));
        return;
    }
    const std::string name = body["file"].get<std::string>();
    const exporting::ExportFile* file = exporting::find_export_file(name);
    if (file == nullptr) {
        respond(error_answer(*req, http::status::not_found, "no export file named '" + name.substr(0, 64) + "'"));
        return;
    }
    std::optional<std::string> study;
    if (body.contains("study") && body["study"].is_string()) {
        study = body["study"].get<std::string>();
    }
    const auto id = area->jobs.create(session.researcher, file->name, now_us());
    if (!id) {
        respond(error_answer(*req, http::status::too_many_requests, "two exports are running; wait for one to finish"));
        return;
    }
    spdlog::info("researcher '{}' exports {}", session.researcher, file->name);
    boost::asio::post(area->pool, [area, file, study, id = *id] {
        try {
            const auto written = write_export_to_temp(*area, *file, study, [area, id](std::size_t done, std::size_t total) {
                area->jobs.progress(id, done, total);
            });
            area->jobs.finish(id, written.path, written.rows, now_us());
        } catch (const std::exception& e) {
            spdlog::error("export job {}: {}", file->name, e.what());
            area->jobs.fail(id, "the export failed; the server log says why", now_us());
        }
    });
    auto status = area->jobs.status(*id, session.researcher);
    respond(json_answer(*req, http::status::accepted, status ? *status : nlohmann::json{{"id", *id}}));
}

void job(const Area& area, RequestPtr req, const auth::SignInSession& session, web::Respond respond)
{
    area->jobs.expire(now_us()); // files nobody fetched go after job_lifetime_us
    const std::string path(web::path_of(req->target()));
    std::string rest = path.substr(jobs_prefix.size());
    const bool wants_file = rest.size() > 5 && rest.substr(rest.size() - 5) == "/file";
    if (wants_file) {
        rest.resize(rest.size() - 5);
    }
    if (!wants_file) {
        const auto status = area->jobs.status(rest, session.researcher);
        if (!status) {
            respond(error_answer(*req, http::status::not_found, "no such export job"));
            return;
        }
        respond(json_answer(*req, http::status::ok, *status));
        return;
    }
    const auto status = area->jobs.status(rest, session.researcher);
    const auto file = area->jobs.take(rest, session.researcher);
    if (!status || !file) {
        respond(error_answer(*req, http::status::not_found, "no finished export job with this id"));
        return;
    }
    on_pool(area, req, respond, [req, respond, file = *file, name = (*status)["file"].get<std::string>()] {
        respond_with_csv(*req, file, name, respond);
    });
}

} // namespace

void add_dashboard_routes(web::RouteTable& routes, const Area& area)
{
    routes.add(web::Route{http::verb::get, "/api/researcher/dashboard", false, guarded(area, dashboard)});
    routes.add(web::Route{http::verb::get, "/api/researcher/plots", false, guarded(area, plots)});
    routes.add(web::Route{http::verb::get, "/api/researcher/participants", false, guarded(area, participants)});
    routes.add(web::Route{http::verb::get, "/api/researcher/exports", false, guarded(area, list_exports)});
    routes.add(web::Route{http::verb::post, "/api/researcher/export-jobs", false, guarded(area, start_job)});
    routes.add(web::Route{http::verb::get, std::string(jobs_prefix), true, guarded(area, job)});
}

} // namespace clicker::researcher
