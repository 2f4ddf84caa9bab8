#pragma once
// The target task of blocks that name none is the environment's true task,
// which lives in the study folder (environments file), not in the database.
// A caller that has the study loaded (the dashboard, `clicker export
// --studies DIR`) adds it to the export options with this.

#include "server/export/export_file.hpp"

namespace clicker::study {
struct Study;
}

namespace clicker::exporting {

// Adds (study.name, environment command) -> true task for every
// environment of the study that has one.
void add_target_tasks(const study::Study& study, ExportOptions& options);

} // namespace clicker::exporting
