#pragma once
// The definition of each export file, one per source file
// (server/export/<name>_file.cpp); export_files.cpp lists them in order.

#include "server/export/csv.hpp"
#include "server/export/export_file.hpp"
#include "server/export/training_blocks.hpp"

namespace clicker::exporting {

[[nodiscard]] ExportFile steps_file();
[[nodiscard]] ExportFile blocks_file();
[[nodiscard]] ExportFile participants_file();
[[nodiscard]] ExportFile responses_file();
[[nodiscard]] ExportFile events_file();
[[nodiscard]] ExportFile payments_file();
[[nodiscard]] ExportFile codebook_definition();

// The columns every training row starts with (steps.csv, blocks.csv).
[[nodiscard]] std::vector<ColumnSpec> block_context_columns();
// The cells of block_context_columns() for one block, written from `at` on.
void block_context_cells(const TrainingBlock& block, std::vector<Cell>& cells, std::size_t at = 0);

} // namespace clicker::exporting
