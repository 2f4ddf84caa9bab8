#include "server/researcher/researcher_routes.hpp"

#include "server/auth/password_hash.hpp"
#include "server/auth/random_token.hpp"
#include "server/auth/researcher_accounts.hpp"
#include "server/export/study_export.hpp"
#include "server/http/responses.hpp"
#include "server/http/static_files.hpp"
#include "server/researcher/dashboard_routes.hpp"
#include "server/researcher/export_download.hpp"
#include "server/researcher/protected_files.hpp"
#include "server/researcher/request_auth.hpp"
#include "server/researcher/researcher_area.hpp"
#include "server/researcher/route_helpers.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <boost/asio/post.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fstream>
#include <memory>

namespace clicker::researcher {

namespace http = boost::beast::http;
using web::Request;
using web::Respond;

namespace {

bool researcher_tables_exist(SQLite::Database& db)
{
    SQLite::Statement q(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = 'researcher_sessions'");
    return q.executeStep();
}

// A hash of a password nobody has, so an unknown name costs the same time
// as a wrong password and does not reveal which names exist.
const std::string& decoy_hash()
{
    static const std::string hash = auth::hash_password("clicker decoy password, never valid");
    return hash;
}

// A check that reached the password: one row each (their rate is bounded
// by the password checks), and a log line, itself rate-limited.
void record_attempt(ResearcherArea& area, const std::string& name, const std::string& address,
                    auth::SignInOutcome outcome)
{
    if (outcome != auth::SignInOutcome::signed_in) {
        area.sign_in_log.log(spdlog::level::warn, fmt::format("researcher sign-in refused: name '{}' from {}: {}", name,
                                                              address, auth::outcome_name(outcome)));
    }
    const bool queued = area.writer->submit(storage::WriteJob{
        [name, address, outcome](SQLite::Database& db) { auth::record_sign_in(db, name, address, outcome, now_us()); },
        [](bool ok, const std::string& error) {
            if (!ok) {
                spdlog::error("recording a sign-in attempt failed: {}", error);
            }
        }});
    if (!queued) {
        spdlog::error("recording a sign-in attempt failed: the write queue is full");
    }
}

// Writes the refusal summary of a finished window (or, with `flush`, of the
// open one): one row and one log line however many attempts it counts.
void write_refusals(ResearcherArea& area, bool flush)
{
    const auto summary = area.refusals.take(now_us(), flush);
    if (!summary) {
        return;
    }
    spdlog::warn("researcher sign-in: {} attempts refused in {:.0f} s (rate limit or busy) from {} addresses, most ({}) "
                 "from {}",
                 summary->refused, static_cast<double>(summary->window_end_us - summary->window_start_us) / 1e6,
                 summary->addresses, summary->top_address_refused, summary->top_address);
    (void)area.writer->submit(storage::WriteJob{
        [s = *summary](SQLite::Database& db) { auth::record_refusals(db, s); },
        [](bool ok, const std::string& error) {
            if (!ok) {
                spdlog::error("recording refused sign-ins failed: {}", error);
            }
        }});
}

// On the password-check thread: the stored hash, the check, and the session.
void check_password(const Area& area, RequestPtr req, Respond respond, const std::string& name,
                    const std::string& password, const std::string& address)
{
    std::optional<std::string> stored;
    try {
        auto db = storage::open_database(area->db_file, storage::Access::read_only);
        if (!researcher_tables_exist(*db)) {
            respond(error_answer(*req, http::status::service_unavailable, "this database has no researcher accounts yet"));
            return;
        }
        stored = auth::password_hash_of(*db, name);
    } catch (const std::exception& e) {
        spdlog::error("sign-in: reading the researcher table failed: {}", e.what());
        respond(error_answer(*req, http::status::internal_server_error, "the account could not be read"));
        return;
    }
    const bool match = auth::verify_password(password, stored ? *stored : decoy_hash()) && stored.has_value();
    if (!match) {
        record_attempt(*area, name, address,
                       stored ? auth::SignInOutcome::wrong_password : auth::SignInOutcome::unknown_user);
        respond(error_answer(*req, http::status::unauthorized, "the name or the password is wrong"));
        return;
    }
    auto issued = std::make_shared<auth::IssuedSession>(area->sessions.issue(name, now_us()));
    const bool secure = over_tls(*req);
    // The cookie goes out only after the session row committed, so a
    // restart never forgets a session a browser holds.
    const bool queued = area->writer->submit(storage::WriteJob{
        [issued, address](SQLite::Database& db) {
            auth::store_session(db, issued->session);
            auth::record_sign_in(db, issued->session.researcher, address, auth::SignInOutcome::signed_in, now_us());
        },
        [area, issued, req, respond, secure](bool ok, const std::string& error) {
            if (!ok) {
                spdlog::error("storing a sign-in session failed: {}", error);
                (void)area->sessions.end(issued->token);
                respond(error_answer(*req, http::status::internal_server_error, "the sign-in could not be stored"));
                return;
            }
            spdlog::info("researcher '{}' signed in", issued->session.researcher);
            auto res = json_answer(*req, http::status::ok,
                                   {{"researcher", issued->session.researcher}, {"csrf_token", issued->session.csrf_token}});
            res.set(http::field::set_cookie, session_set_cookie(issued->token, secure, area->cookie_path));
            respond(std::move(res));
        }});
    if (!queued) {
        (void)area->sessions.end(issued->token);
        respond(error_answer(*req, http::status::service_unavailable, "the server is busy; try again"));
    }
}

// On the I/O thread: everything cheap (the body, the rate limits) answers at
// once; only an attempt within the limits waits for a password check.
void sign_in(const Area& area, RequestPtr req, Respond respond)
{
    const auto body = nlohmann::json::parse(req->body(), nullptr, false);
    if (!body.is_object() || !body.contains("name") || !body["name"].is_string() || !body.contains("password") ||
        !body["password"].is_string()) {
        respond(error_answer(*req, http::status::bad_request, "send JSON {\"name\": ..., \"password\": ...}"));
        return;
    }
    std::string name = body["name"].get<std::string>();
    std::string password = body["password"].get<std::string>();
    std::string address = client_address(*req);
    if (!auth::valid_researcher_name(name) || password.size() > auth::maximum_password_length) {
        respond(error_answer(*req, http::status::unauthorized, "the name or the password is wrong"));
        return;
    }
    const auto now = auth::SignInLimiter::Clock::now();
    // '*' is no valid name, so the per-address count never meets a real name's.
    if (!area->address_limiter.allow("*", address, now) || !area->limiter.allow(name, address, now)) {
        area->refusals.record(name, address, now_us());
        auto res = error_answer(*req, http::status::too_many_requests,
                                "too many sign-in attempts for this name; wait a minute and try again");
        res.set(http::field::retry_after, "60");
        respond(std::move(res));
        return;
    }
    const std::string key = address;
    const bool queued = area->hashing.submit(
        key, [area, req, respond, name = std::move(name), password = std::move(password), address = std::move(address)] {
            check_password(area, req, respond, name, password, address);
        });
    if (!queued) {
        area->refusals.record(body["name"].get<std::string>(), key, now_us());
        auto res = error_answer(*req, http::status::service_unavailable, "the server is busy; try again in a moment");
        res.set(http::field::retry_after, "1");
        respond(std::move(res));
    }
}

void sign_out(const Area& area, const Request& req, const auth::SignInSession& session, Respond respond)
{
    (void)area->sessions.end(session_token(req));
    const std::string hash = session.token_hash;
    const auto version = req.version();
    const bool keep_alive = req.keep_alive();
    const bool secure = over_tls(req);
    const bool queued = area->writer->submit(storage::WriteJob{
        [hash](SQLite::Database& db) { auth::end_session(db, hash, now_us()); },
        [respond, version, keep_alive, secure, path = area->cookie_path](bool ok, const std::string& error) {
            if (!ok) {
                spdlog::error("ending a sign-in session failed: {}", error);
            }
            auto res = web::text_response(http::status::ok, version, keep_alive, "{\"signed_out\":true}\n",
                                          "application/json");
            res.set(http::field::set_cookie, session_clear_cookie(secure, path));
            respond(std::move(res));
        }});
    if (!queued) {
        auto res = web::text_response(http::status::ok, version, keep_alive, "{\"signed_out\":true}\n", "application/json");
        res.set(http::field::set_cookie, session_clear_cookie(secure, area->cookie_path));
        respond(std::move(res));
    }
}

void download(const Area& area, RequestPtr req, const auth::SignInSession& session, Respond respond)
{
    const std::string path(web::path_of(req->target()));
    const std::string file_name = path.substr(std::string_view("/api/researcher/export/").size());
    const exporting::ExportFile* file = exporting::find_export_file(file_name);
    if (file == nullptr) {
        respond(error_answer(*req, http::status::not_found, "no export file named '" + file_name + "'"));
        return;
    }
    bool malformed = false;
    const std::optional<std::string> study = query_param(req->target(), "study", malformed);
    if (malformed) {
        respond(error_answer(*req, http::status::bad_request, "malformed study name"));
        return;
    }
    spdlog::info("researcher '{}' downloads {}", session.researcher, file_name);
    on_pool(area, req, respond, [area, req, respond, file, study] {
        const TempExport written = write_export_to_temp(*area, *file, study);
        respond_with_csv(*req, written.path, file->name, respond);
    });
}

// The area's pages: the sign-in page for everyone, the rest for signed-in
// researchers. Without a session a page request gets the sign-in page with
// status 401, so the address bar keeps the page to return to.
void pages(const Area& area, Request&& request, Respond respond)
{
    const std::string path(web::path_of(request.target()));
    std::string relative = path.substr(std::string_view("/researcher/").size());
    if (relative.empty() || relative.back() == '/') {
        relative += "index.html";
    }
    const auto folder = area->web_root / "researcher";
    const bool is_signed_in = signed_in(area->sessions, request).has_value();
    if (!is_signed_in && !is_public_researcher_file(relative)) {
        const bool page = relative.size() > 5 && relative.substr(relative.size() - 5) == ".html";
        const auto sign_in_page = file_under(folder, "sign-in.html");
        if (page && sign_in_page) {
            respond(file_response(request, *sign_in_page, http::status::unauthorized));
        } else {
            respond(error_answer(request, http::status::unauthorized, "sign in first"));
        }
        return;
    }
    const auto file = file_under(folder, relative);
    if (!file) {
        respond(error_answer(request, http::status::not_found, "not found"));
        return;
    }
    respond(file_response(request, *file, http::status::ok));
}

// /vendor/<name> -> web/node_modules/uplot/dist/<name>: the plotting
// library, installed by scripts/setup.sh (npm ci in web/), never a CDN.
void vendor(const Area& area, Request&& request, Respond respond)
{
    const std::string path(web::path_of(request.target()));
    const std::string relative = path.substr(std::string_view("/vendor/").size());
    const auto file = file_under(area->web_root / "node_modules" / "uplot" / "dist", relative);
    if (!file) {
        respond(web::text_response(http::status::not_found, request.version(), request.keep_alive(), "not found\n"));
        return;
    }
    respond(file_response(request, *file, http::status::ok));
}

void load_sessions(ResearcherArea& area)
{
    try {
        auto db = storage::open_database(area.db_file, storage::Access::read_only);
        if (!researcher_tables_exist(*db)) {
            return;
        }
        for (const auto& s : auth::active_sessions(*db, now_us())) {
            area.sessions.restore(s);
        }
    } catch (const std::exception& e) {
        spdlog::warn("researcher sessions not restored: {}", e.what());
    }
}

} // namespace

std::shared_ptr<ResearcherArea> add_researcher_routes(web::RouteTable& routes, const ResearcherSetup& setup)
{
    auto area = std::make_shared<ResearcherArea>();
    area->db_file = setup.db_file;
    area->web_root = setup.web_root;
    area->study = setup.study;
    area->writer = setup.writer;
    area->cookie_path = setup.cookie_path;
    load_sessions(*area);
    // The refusal summaries are written from the password-check thread,
    // which the area owns (so a raw pointer cannot outlive it).
    area->hashing.start([raw = area.get()] { write_refusals(*raw, false); });

    routes.add(web::Route{http::verb::post, "/api/researcher/sign-in", false,
                          [area](Request&& request, Respond respond) {
                              auto req = std::make_shared<Request>(std::move(request));
                              if (!same_origin(*req)) {
                                  respond(error_answer(*req, http::status::forbidden, "cross-site sign-in refused"));
                                  return;
                              }
                              // The limits answer here; the password check (a tenth of a
                              // second or more) runs on its own thread (area->hashing).
                              sign_in(area, req, respond);
                          }});
    routes.add(web::Route{http::verb::post, "/api/researcher/sign-out", false,
                          guarded(area, [](const Area& a, RequestPtr req, const auth::SignInSession& s, Respond respond) {
                              sign_out(a, *req, s, std::move(respond));
                          })});
    routes.add(web::Route{http::verb::get, "/api/researcher/session", false,
                          guarded(area, [](const Area&, RequestPtr req, const auth::SignInSession& s, Respond respond) {
                              respond(json_answer(*req, http::status::ok,
                                                  {{"researcher", s.researcher}, {"csrf_token", s.csrf_token}}));
                          })});
    // The full health report (/healthz tells strangers only the status).
    routes.add(web::Route{http::verb::get, "/api/researcher/health", false,
                          guarded(area, [report = setup.health_report](const Area&, RequestPtr req,
                                                                       const auth::SignInSession&, Respond r) {
                              r(json_answer(*req, http::status::ok, report ? report() : nlohmann::json::object()));
                          })});
    add_dashboard_routes(routes, area);
    add_withdrawal_routes(routes, area, setup.rights);
    add_preview_route(routes, area, setup.start_preview);
    routes.add(web::Route{http::verb::get, "/api/researcher/export/", true, guarded(area, download)});
    // Any other /api/researcher/ path: 401 without a session, 404 with one.
    for (const auto verb : {http::verb::get, http::verb::post}) {
        routes.add(web::Route{verb, "/api/researcher/", true,
                              guarded(area, [](const Area&, RequestPtr req, const auth::SignInSession&, Respond respond) {
                                  respond(error_answer(*req, http::status::not_found, "no such researcher route"));
                              })});
    }
    routes.add(web::Route{http::verb::get, "/researcher/", true,
                          [area](Request&& r, Respond respond) { pages(area, std::move(r), std::move(respond)); }});
    routes.add(web::Route{http::verb::get, "/vendor/", true,
                          [area](Request&& r, Respond respond) { vendor(area, std::move(r), std::move(respond)); }});
    return area;
}

void stop_researcher_area(ResearcherArea& area)
{
    area.hashing.stop();
    area.pool.join();
    write_refusals(area, true); // before the writer stops: the last window's summary
}

} // namespace clicker::researcher
