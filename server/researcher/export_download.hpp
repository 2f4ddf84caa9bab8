#pragma once
// One export file from the dashboard, through the same code as
// `clicker export` (server/export/study_export.hpp): written to a temporary
// file on a read-only connection, then streamed from disk, so a
// million-step file never sits in memory.

#include "server/export/export_file.hpp"
#include "server/http/request.hpp"
#include "server/http/route_table.hpp"
#include "server/researcher/researcher_area.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace clicker::researcher {

// The export options for `study` (every study when empty), with what only
// the served study's folder knows (its environments' target tasks).
[[nodiscard]] exporting::ExportOptions export_options(const ResearcherArea& area, const std::optional<std::string>& study);

struct TempExport {
    std::filesystem::path path; // the caller removes it
    std::size_t rows = 0;
};
using RowProgress = std::function<void(std::size_t rows_done, std::size_t rows_total)>;

// The file is 0600 in the area's private directory (private_temp_dir.hpp).
[[nodiscard]] TempExport write_export_to_temp(ResearcherArea& area, const exporting::ExportFile& file,
                                              const std::optional<std::string>& study, const RowProgress& progress = {});

// Answers with the CSV at `path` as an attachment named `name` and removes
// the path (the open descriptor keeps the data until it is sent).
void respond_with_csv(const web::Request& req, const std::filesystem::path& path, const std::string& name,
                      const web::Respond& respond);

} // namespace clicker::researcher
