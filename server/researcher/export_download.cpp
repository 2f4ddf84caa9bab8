#include "server/researcher/export_download.hpp"

#include "server/auth/random_token.hpp"
#include "server/export/study_export.hpp"
#include "server/export/study_targets.hpp"
#include "server/http/responses.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>

#include <fstream>
#include <stdexcept>

namespace clicker::researcher {

namespace http = boost::beast::http;

exporting::ExportOptions export_options(const ResearcherArea& area, const std::optional<std::string>& study)
{
    exporting::ExportOptions options;
    options.study = study;
    if (area.study != nullptr) {
        exporting::add_target_tasks(*area.study, options);
    }
    return options;
}

TempExport write_export_to_temp(ResearcherArea& area, const exporting::ExportFile& file,
                                const std::optional<std::string>& study, const RowProgress& progress)
{
    TempExport out;
    out.path = area.export_files.create_file(auth::random_token() + ".csv");
    try {
        auto db = storage::open_database(area.db_file, storage::Access::read_only);
        std::ofstream stream(out.path, std::ios::binary | std::ios::trunc);
        out.rows = exporting::write_export_file(*db, file, export_options(area, study), stream,
                                                [&progress](const std::string&, std::size_t done, std::size_t total) {
                                                    if (progress) {
                                                        progress(done, total);
                                                    }
                                                });
        stream.flush();
        if (!stream) {
            throw std::runtime_error("writing the temporary export failed");
        }
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove(out.path, ec);
        throw;
    }
    return out;
}

void respond_with_csv(const web::Request& req, const std::filesystem::path& path, const std::string& name,
                      const web::Respond& respond)
{
    http::file_body::value_type body;
    boost::beast::error_code ec;
    body.open(path.c_str(), boost::beast::file_mode::scan, ec);
    std::error_code removed;
    std::filesystem::remove(path, removed);
    if (ec) {
        throw std::runtime_error("reopening the temporary export failed");
    }
    const auto size = body.size();
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(http::status::ok, req.version())};
    web::add_security_headers(res);
    res.set(http::field::content_type, "text/csv; charset=utf-8; header=present");
    res.set(http::field::content_disposition, "attachment; filename=\"" + name + "\"");
    res.set(http::field::cache_control, "no-store");
    res.content_length(size);
    res.keep_alive(req.keep_alive());
    respond(std::move(res));
}

} // namespace clicker::researcher
